#pragma once
/// The topic table: every topic's wire name and QoS, by sample type. The DDS backends
/// create their topics from it, the fault bus names drop rates by it and validation names
/// rejected samples by it, so a topic is described in one place.

#include <array>
#include <string_view>

#include "yard/core/messages.hpp"
#include "yard/transport/qos.hpp"

namespace yard::transport {

struct TopicSpec {
  const char* name;  ///< the DDS topic name (the IDL type is yard::<name>)
  TopicQos qos;      ///< writer QoS; readers use qos.for_reader()
};

/// The topic of sample type T; defined for the eight message types only.
template <typename T>
inline constexpr TopicSpec kTopic = T::no_topic_for_this_type;

template <>
inline constexpr TopicSpec kTopic<core::RunConfig>{"RunConfig", kConfigQos};
template <>
inline constexpr TopicSpec kTopic<core::TickMessage>{"Tick", kEventQos};
template <>
inline constexpr TopicSpec kTopic<core::Arrival>{"Arrival", kEventQos};
template <>
inline constexpr TopicSpec kTopic<core::TaskCompletion>{"TaskCompletion", kEventQos};
template <>
inline constexpr TopicSpec kTopic<core::InspectionFailure>{"InspectionFailure", kEventQos};
template <>
inline constexpr TopicSpec kTopic<core::VehicleState>{"VehicleState", kStateQos};
template <>
inline constexpr TopicSpec kTopic<core::StationStatus>{"StationStatus", kStateQos};
template <>
inline constexpr TopicSpec kTopic<core::ParticipantStatus>{"ParticipantStatus", kStateQos};

/// Every topic name, in the order of the Bus interface.
inline constexpr std::array<std::string_view, 8> kTopicNames{
    kTopic<core::RunConfig>.name,      kTopic<core::TickMessage>.name,       kTopic<core::Arrival>.name,
    kTopic<core::TaskCompletion>.name, kTopic<core::InspectionFailure>.name, kTopic<core::VehicleState>.name,
    kTopic<core::StationStatus>.name,  kTopic<core::ParticipantStatus>.name};

}  // namespace yard::transport
