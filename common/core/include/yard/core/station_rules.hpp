#pragma once
/// How a station admits vehicles. The station agent is the authority; vehicles that plan
/// ahead only read the statuses it publishes.

#include <vector>

#include "yard/core/snapshot.hpp"

namespace yard::core {

/// True while `v` is inside a station (doing a task, done and waiting to leave, parked).
inline bool is_inside(const VehicleState& v) {
  return v.status == VehicleStatus::in_station || v.status == VehicleStatus::parked ||
         v.status == VehicleStatus::failed_inspection;
}

inline bool is_on_road(const VehicleState& v) {
  return v.status == VehicleStatus::driving || v.status == VehicleStatus::at_gate ||
         (v.status == VehicleStatus::stranded && v.cell.on_grid() && v.bay < 0);
}

/// True if a vehicle may go from `before` (its state of tick k-1) to `after` (tick k) in one
/// tick: stay, drive to a neighbouring road cell the yard allows, enter a station from its
/// gate, leave it onto its exit, come in onto the entrance, or leave the yard from the exit.
/// The world counts the steps that are not; receivers drop them as impossible moves.
bool legal_step(const Yard& yard, const VehicleState& before, const VehicleState& after);
/// True if `first` may be the first state of a vehicle: outside, or already on the entrance.
bool legal_first_state(const Yard& yard, const VehicleState& first);

/// Status of station `id` at tick `tick` from its previous status and the vehicle states of
/// tick-1 (sorted by id). Occupants are the vehicles that report being inside. An admission
/// lasts while the vehicle keeps asking; new requests are admitted in id order while
/// occupants + admitted < capacity, each given the lowest free bay.
StationStatus next_station_status(const Yard& yard, StationId id, const StationStatus& previous,
                                  const std::vector<VehicleState>& vehicles, Tick tick);

}  // namespace yard::core
