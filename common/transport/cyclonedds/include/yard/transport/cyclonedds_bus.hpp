#pragma once
/// Eclipse Cyclone DDS backend of the Bus (C API; the C++ binding is not packaged in
/// Debian). One Bus is one DDS participant with one writer and one reader per topic. No
/// Cyclone header is visible through this file.

#include <memory>

#include "yard/transport/registry.hpp"

namespace yard::transport {

/// A participant on domain options.domain_id. options.profile, when set, is a Cyclone XML
/// configuration file applied to that domain (first participant of the domain in this
/// process); otherwise CYCLONEDDS_URI or Cyclone's defaults apply. Throws TransportError.
std::unique_ptr<Bus> make_cyclonedds_bus(const BusOptions& options);

}  // namespace yard::transport
