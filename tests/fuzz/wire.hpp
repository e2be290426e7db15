#pragma once
// The received bytes of one sample, decoded the way each vendor's reader decodes them (its
// own generated deserializer), then converted to the domain struct by the backend's
// conversion file. Used by fuzz_wire.cpp; each vendor lives in a translation unit of its own
// because both generate a header named yard.h.

#include <cstdint>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/transport/batching.hpp"

namespace yard::fuzz {

/// A VehicleStates sample: the states and report a backend hands on, and the key they came under.
struct StateBatch {
  std::uint64_t origin = 0;
  transport::Batch<core::VehicleState> batch;
  bool operator==(const StateBatch&) const = default;
};

/// A StationStatuses sample, likewise.
struct StationBatch {
  std::uint64_t origin = 0;
  transport::Batch<core::StationStatus> batch;
  bool operator==(const StationBatch&) const = default;
};

/// One alternative per topic of idl/yard.idl, in the order of topic_count.
using WireMessage = std::variant<core::RunConfig, core::TickMessage, core::Arrival, core::TaskCompletion,
                                 core::InspectionFailure, StateBatch, StationBatch, core::ParticipantStatus>;
inline constexpr std::size_t kTopicCount = std::variant_size_v<WireMessage>;

/// `body`: XCDR1 little-endian, without the 4-byte encapsulation header. Empty when the
/// vendor rejects the bytes.
std::optional<WireMessage> decode_with_cyclonedds(std::size_t topic, std::span<const std::uint8_t> body);
std::optional<WireMessage> decode_with_fastdds(std::size_t topic, std::span<const std::uint8_t> body);

/// The bytes a Cyclone DDS writer sends for `message` (body only, as above).
std::vector<std::uint8_t> encode_with_cyclonedds(const WireMessage& message);

}  // namespace yard::fuzz
