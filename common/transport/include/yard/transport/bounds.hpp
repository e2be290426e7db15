#pragma once
/// The bounds of idl/yard.idl, checked before a sample is sent on any backend, so that an
/// oversized sample is an error at the sender on every transport alike.

#include <stdexcept>

#include "yard/core/messages.hpp"

namespace yard::transport {

inline constexpr std::size_t kMaxOccupants = 1024;   ///< yard::MAX_OCCUPANTS
inline constexpr std::size_t kMaxName = 64;          ///< yard::MAX_NAME
inline constexpr std::size_t kMaxVehicleIds = 4096;  ///< yard::MAX_VEHICLES
/// VehicleStates of one batch sample (yard::MAX_BATCH): a participant that publishes more
/// between two flushes sends them as several batches.
inline constexpr std::size_t kMaxBatchStates = 128;
/// StationStatuses of one batch sample (yard::MAX_STATIONS).
inline constexpr std::size_t kMaxBatchStations = 64;
/// Batches per writer a late joiner is handed (Cyclone DDS's durability-service depth; Fast
/// DDS hands it the writer's whole history): the newest state of every vehicle one
/// participant can publish in one tick.
inline constexpr int kLateJoinerBatches = static_cast<int>(kMaxVehicleIds / kMaxBatchStates);

class BoundsError : public std::length_error {
 public:
  using std::length_error::length_error;
};

/// Throw BoundsError naming the topic, the field, its size and its bound.
void check_bounds(const core::TickMessage& sample);
void check_bounds(const core::VehicleState& sample);
void check_bounds(const core::StationStatus& sample);
void check_bounds(const core::RunConfig& sample);
void check_bounds(const core::ParticipantStatus& sample);

}  // namespace yard::transport
