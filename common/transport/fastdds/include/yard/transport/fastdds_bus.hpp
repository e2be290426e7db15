#pragma once
/// eProsima Fast DDS backend of the Bus. One Bus is one DomainParticipant with one writer and
/// one reader per topic. No Fast DDS header is visible through this file.

#include <memory>

#include "yard/transport/registry.hpp"

namespace yard::transport {

/// A participant on domain options.domain_id. options.profile, when set, is a Fast DDS XML
/// profiles file, loaded before any default QoS is read (else Fast DDS ignores it); its
/// default participant profile then applies. Throws TransportError.
std::unique_ptr<Bus> make_fastdds_bus(const BusOptions& options);

}  // namespace yard::transport
