// Cyclone DDS's receive path for one sample: dds_stream_normalize_data checks and byte-swaps
// the CDR in place (rejecting what does not fit the type: short input, over-long sequences
// and strings, bad booleans), then dds_stream_read fills the generated C struct.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <algorithm>
#include <cstring>

#include "convert.hpp"
#include "wire.hpp"

namespace yard::fuzz {
namespace {

/// CDR_ENC_VERSION_1 of Cyclone's q_protocol.h: the project's types are @final, XCDR1.
constexpr std::uint32_t kXcdr1 = 1;

template <typename CType>
WireMessage message_of(const CType& sample) {
  return WireMessage{transport::cyclonedds::from_c(sample)};
}
WireMessage message_of(const yard_VehicleStates& sample) {
  return WireMessage{StateBatch{sample.origin, transport::cyclonedds::from_c(sample)}};
}
WireMessage message_of(const yard_StationStatuses& sample) {
  return WireMessage{StationBatch{sample.origin, transport::cyclonedds::from_c(sample)}};
}

template <typename CType>
std::optional<WireMessage> decode(const dds_topic_descriptor_t& descriptor, std::span<const std::uint8_t> body) {
  if (body.size() > UINT32_MAX / 2) return std::nullopt;
  const auto size = static_cast<std::uint32_t>(body.size());
  // Normalizing writes into the buffer; never hand it a null pointer, even for no bytes.
  std::vector<char> buffer(std::max<std::size_t>(body.size(), 1));
  std::memcpy(buffer.data(), body.data(), body.size());
  std::uint32_t offset = 0;
  if (dds_stream_normalize_data(buffer.data(), &offset, size, false, kXcdr1, descriptor.m_ops) == nullptr) {
    return std::nullopt;
  }
  CType sample{};
  dds_istream_t in;
  dds_istream_init(&in, size, buffer.data(), kXcdr1);
  dds_stream_read(&in, reinterpret_cast<char*>(&sample), descriptor.m_ops);
  dds_istream_fini(&in);
  WireMessage out = message_of(sample);
  dds_stream_free_sample(&sample, descriptor.m_ops);
  return out;
}

std::vector<std::uint8_t> encode(const dds_topic_descriptor_t& descriptor, const void* sample) {
  dds_ostream_t out;
  dds_ostream_init(&out, 0, kXcdr1);
  dds_stream_write(&out, static_cast<const char*>(sample), descriptor.m_ops);
  std::vector<std::uint8_t> bytes(out.m_buffer, out.m_buffer + out.m_index);
  dds_ostream_fini(&out);
  return bytes;
}

}  // namespace

std::optional<WireMessage> decode_with_cyclonedds(std::size_t topic, std::span<const std::uint8_t> body) {
  switch (topic) {
    case 0:
      return decode<yard_RunConfig>(yard_RunConfig_desc, body);
    case 1:
      return decode<yard_Tick>(yard_Tick_desc, body);
    case 2:
      return decode<yard_Arrival>(yard_Arrival_desc, body);
    case 3:
      return decode<yard_TaskCompletion>(yard_TaskCompletion_desc, body);
    case 4:
      return decode<yard_InspectionFailure>(yard_InspectionFailure_desc, body);
    case 5:
      return decode<yard_VehicleStates>(yard_VehicleStates_desc, body);
    case 6:
      return decode<yard_StationStatuses>(yard_StationStatuses_desc, body);
    default:
      return decode<yard_ParticipantStatus>(yard_ParticipantStatus_desc, body);
  }
}

std::vector<std::uint8_t> encode_with_cyclonedds(const WireMessage& message) {
  namespace c = transport::cyclonedds;
  return std::visit(
      [](const auto& m) -> std::vector<std::uint8_t> {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, core::RunConfig>) {
          const auto s = c::to_c(m);
          return encode(yard_RunConfig_desc, &s);
        } else if constexpr (std::is_same_v<T, core::TickMessage>) {
          std::vector<std::uint32_t> stale, stale_stations;
          const auto s = c::to_c(m, stale, stale_stations);
          return encode(yard_Tick_desc, &s);
        } else if constexpr (std::is_same_v<T, core::Arrival>) {
          const auto s = c::to_c(m);
          return encode(yard_Arrival_desc, &s);
        } else if constexpr (std::is_same_v<T, core::TaskCompletion>) {
          const auto s = c::to_c(m);
          return encode(yard_TaskCompletion_desc, &s);
        } else if constexpr (std::is_same_v<T, core::InspectionFailure>) {
          const auto s = c::to_c(m);
          return encode(yard_InspectionFailure_desc, &s);
        } else if constexpr (std::is_same_v<T, StateBatch>) {
          std::vector<std::vector<yard_Cell>> cells;
          std::vector<yard_VehicleState> elements;
          std::vector<yard_ParticipantStatus> report;
          const auto s = c::to_c(m.origin, m.batch, cells, elements, report);
          return encode(yard_VehicleStates_desc, &s);
        } else if constexpr (std::is_same_v<T, StationBatch>) {
          std::vector<std::vector<yard_Occupant>> occupants, admitted;
          std::vector<yard_StationStatus> elements;
          std::vector<yard_ParticipantStatus> report;
          const auto s = c::to_c(m.origin, m.batch, occupants, admitted, elements, report);
          return encode(yard_StationStatuses_desc, &s);
        } else {
          const auto s = c::to_c(m);
          return encode(yard_ParticipantStatus_desc, &s);
        }
      },
      message);
}

}  // namespace yard::fuzz
