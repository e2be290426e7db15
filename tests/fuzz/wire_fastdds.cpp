// Fast DDS's receive path for one sample: the PubSubType fastddsgen generated deserializes
// the payload (encapsulation header first) into the generated class, as DataReader::take
// does before handing it over, through the backend's DropsMalformed.
#include <cstring>

#include "convert.hpp"
#include "drops_malformed.hpp"
#include "wire.hpp"
#include "yardPubSubTypes.h"

namespace yard::fuzz {
namespace {

template <typename Sample>
WireMessage message_of(const Sample& sample) {
  return WireMessage{transport::fastdds::from_dds(sample)};
}
WireMessage message_of(const ::yard::VehicleStates& sample) {
  return WireMessage{StateBatch{sample.origin(), transport::fastdds::from_dds(sample)}};
}
WireMessage message_of(const ::yard::StationStatuses& sample) {
  return WireMessage{StationBatch{sample.origin(), transport::fastdds::from_dds(sample)}};
}

template <typename PubSubType, typename Sample>
std::optional<WireMessage> decode(std::span<const std::uint8_t> body) {
  if (body.size() > UINT32_MAX / 2) return std::nullopt;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(body.size() + 4));
  // CDR_LE encapsulation, as every writer of this project sends.
  const std::uint8_t header[4] = {0x00, 0x01, 0x00, 0x00};
  std::memcpy(payload.data, header, sizeof header);
  if (!body.empty()) std::memcpy(payload.data + 4, body.data(), body.size());
  payload.length = static_cast<std::uint32_t>(body.size() + 4);
  transport::fastdds::DropsMalformed<PubSubType> type;
  Sample sample;
  if (!type.deserialize(&payload, &sample)) return std::nullopt;
  return message_of(sample);
}

}  // namespace

std::optional<WireMessage> decode_with_fastdds(std::size_t topic, std::span<const std::uint8_t> body) {
  switch (topic) {
    case 0:
      return decode<::yard::RunConfigPubSubType, ::yard::RunConfig>(body);
    case 1:
      return decode<::yard::TickPubSubType, ::yard::Tick>(body);
    case 2:
      return decode<::yard::ArrivalPubSubType, ::yard::Arrival>(body);
    case 3:
      return decode<::yard::TaskCompletionPubSubType, ::yard::TaskCompletion>(body);
    case 4:
      return decode<::yard::InspectionFailurePubSubType, ::yard::InspectionFailure>(body);
    case 5:
      return decode<::yard::VehicleStatesPubSubType, ::yard::VehicleStates>(body);
    case 6:
      return decode<::yard::StationStatusesPubSubType, ::yard::StationStatuses>(body);
    default:
      return decode<::yard::ParticipantStatusPubSubType, ::yard::ParticipantStatus>(body);
  }
}

}  // namespace yard::fuzz
