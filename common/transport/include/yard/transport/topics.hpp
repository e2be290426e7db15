#pragma once
/// The topic table: every topic's wire name, QoS and which roles write and read it, by sample
/// type. The DDS backends create their topics and endpoints from it, the fault bus names drop
/// rates by it, validation names rejected samples by it and the secured yard's permissions
/// (deploy/security/make-pki.sh) grant what it says, so a topic is described in one place.

#include <array>
#include <cstdint>
#include <string_view>

#include "yard/core/messages.hpp"
#include "yard/transport/qos.hpp"

namespace yard::transport {

/// What a participant is in the run. It decides the endpoints a DDS participant opens, and
/// in a secured yard the permissions of its certificate.
enum class Role : std::uint8_t {
  world,     ///< yardsim: the clock, the events and the referee
  stations,  ///< a yard-station host
  vehicles,  ///< a yard-agent host or an embedded vehicle
  monitor,   ///< an outside reader: reads everything, writes nothing
  any,       ///< every endpoint (tests and tools that play several parts)
};

/// A set of roles, one bit per Role.
using Roles = std::uint8_t;
constexpr Roles roles_bit(Role r) {
  return static_cast<Roles>(1U << static_cast<unsigned>(r));
}

/// Every role reads every topic, so that each writer of a run is matched by every participant
/// (its own included) before the run starts, whatever its role (World::all_joined); what
/// roles differ in is what they write.
struct TopicSpec {
  const char* name;  ///< the sample's name, as logs and fault options spell it
  TopicQos qos;      ///< writer QoS; readers use reader_qos(role)
  Roles writers;     ///< roles that publish it (Role::any always does)
  /// The DDS topic, when samples travel in batches of another type (the IDL type is
  /// yard::<batch>); otherwise the topic is `name`.
  const char* batch = nullptr;

  /// The DDS topic name (the IDL type is yard::<topic()>).
  [[nodiscard]] constexpr const char* topic() const { return batch != nullptr ? batch : name; }

  [[nodiscard]] constexpr bool written_by(Role r) const { return r == Role::any || (writers & roles_bit(r)) != 0; }
  /// True for the topics of the world's own voice (RunConfig, Tick, the events), which no
  /// host writes.
  [[nodiscard]] constexpr bool only_world_writes() const { return writers == roles_bit(Role::world); }
  /// The QoS of this topic's reader in a participant of role `r`.
  [[nodiscard]] constexpr TopicQos reader_qos(Role r) const {
    return r == Role::monitor ? qos.for_monitor(kMonitorReaderDepth) : qos.for_reader();
  }
};

inline constexpr Roles kWorld = roles_bit(Role::world);

/// The topic of sample type T; defined for the eight message types only. The world also
/// writes vehicle and station states: those it holds for a stopped host.
template <typename T>
inline constexpr TopicSpec kTopic = T::no_topic_for_this_type;

template <>
inline constexpr TopicSpec kTopic<core::RunConfig>{"RunConfig", kConfigQos, kWorld};
template <>
inline constexpr TopicSpec kTopic<core::TickMessage>{"Tick", kEventQos, kWorld};
template <>
inline constexpr TopicSpec kTopic<core::Arrival>{"Arrival", kEventQos, kWorld};
template <>
inline constexpr TopicSpec kTopic<core::TaskCompletion>{"TaskCompletion", kEventQos, kWorld};
template <>
inline constexpr TopicSpec kTopic<core::InspectionFailure>{"InspectionFailure", kEventQos, kWorld};
template <>
inline constexpr TopicSpec kTopic<core::VehicleState>{"VehicleState", kStateQos, kWorld | roles_bit(Role::vehicles),
                                                      "VehicleStates"};
template <>
inline constexpr TopicSpec kTopic<core::StationStatus>{"StationStatus", kStateQos, kWorld | roles_bit(Role::stations),
                                                       "StationStatuses"};
template <>
inline constexpr TopicSpec kTopic<core::ParticipantStatus>{"ParticipantStatus", kStateQos,
                                                           roles_bit(Role::stations) | roles_bit(Role::vehicles)};

/// Every DDS topic name, in the order of the Bus interface.
inline constexpr std::array<std::string_view, 8> kDdsTopicNames{
    kTopic<core::RunConfig>.topic(),      kTopic<core::TickMessage>.topic(),       kTopic<core::Arrival>.topic(),
    kTopic<core::TaskCompletion>.topic(), kTopic<core::InspectionFailure>.topic(), kTopic<core::VehicleState>.topic(),
    kTopic<core::StationStatus>.topic(),  kTopic<core::ParticipantStatus>.topic()};

/// Every sample name, in the order of the Bus interface.
inline constexpr std::array<std::string_view, 8> kTopicNames{
    kTopic<core::RunConfig>.name,      kTopic<core::TickMessage>.name,       kTopic<core::Arrival>.name,
    kTopic<core::TaskCompletion>.name, kTopic<core::InspectionFailure>.name, kTopic<core::VehicleState>.name,
    kTopic<core::StationStatus>.name,  kTopic<core::ParticipantStatus>.name};

/// The role's name as options and identities spell it ("world", "vehicles", ...).
constexpr std::string_view role_name(Role r) {
  constexpr std::array<std::string_view, 5> names{"world", "stations", "vehicles", "monitor", "any"};
  return names[static_cast<std::size_t>(r)];
}

}  // namespace yard::transport
