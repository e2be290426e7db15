#pragma once
/// Registers every backend built into this binary (inproc always; cyclonedds and fastdds when
/// YARD_WITH_CYCLONEDDS / YARD_WITH_FASTDDS were on). Idempotent and thread-safe; call it
/// before make_bus in an executable.

namespace yard::transport {

void register_builtin_transports();

}  // namespace yard::transport
