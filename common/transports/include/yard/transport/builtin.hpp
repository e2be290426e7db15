#pragma once
/// Registers every backend built with this tree: inproc always; cyclonedds and fastdds when
/// YARD_WITH_CYCLONEDDS / YARD_WITH_FASTDDS were on. Those two are plugin modules
/// (yard/transport/plugin.hpp) loaded by the first make_bus that names them, so a process maps
/// only the vendor it uses; a missing or foreign module is a TransportError from make_bus.
/// Idempotent and thread-safe; call it before make_bus in an executable.

namespace yard::transport {

void register_builtin_transports();

}  // namespace yard::transport
