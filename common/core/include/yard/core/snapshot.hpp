#pragma once
/// What every participant knows when it decides tick k: the states of tick k-1 and the
/// events of tick k, in canonical order. Plans are pure functions of a snapshot.

#include <cstdint>
#include <vector>

#include "yard/core/messages.hpp"

namespace yard::core {

struct Snapshot {
  Tick tick = 0;                            ///< the tick being decided (k)
  std::vector<VehicleState> vehicles;       ///< states of k-1, sorted by vehicle id
  std::vector<StationStatus> stations;      ///< statuses of k-1, index = station id
  std::vector<Arrival> arrivals;            ///< events of k, sorted by vehicle id
  std::vector<TaskCompletion> completions;  ///< events of k, sorted by vehicle id
  std::vector<InspectionFailure> failures;  ///< events of k, sorted by vehicle id
  /// Paced runs: vehicles whose state of k-1 is missing, ascending. Each appears in
  /// `vehicles` with its last agreed state (an older tick) and is planned around, not planned.
  std::vector<VehicleId> stale;
  /// Paced runs: stations whose status of k-1 is missing, ascending. Each appears in
  /// `stations` with its last agreed status: it admits nobody new, and a vehicle at its gate
  /// waits for it instead of taking the silence for "full".
  std::vector<StationId> stale_stations;
};

/// Sorts every list into canonical order, so that the order in which messages arrived can
/// never change a decision. Stations missing from `stations` get an empty status.
void canonicalize(Snapshot& snapshot, const Yard& yard);

/// Stable digest of every field of the snapshot.
std::uint64_t hash(const Snapshot& snapshot);

/// A vehicle as the snapshot implies it at tick k: its state of k-1 with the events of k
/// applied (task ended, inspection failed), or a new vehicle waiting outside for arrivals.
VehicleState apply_events(const Yard& yard, const Snapshot& snapshot, const VehicleState& previous);
VehicleState arrived_vehicle(const Arrival& arrival);

/// Every vehicle present at tick k (previous states with events applied, plus arrivals),
/// sorted by id. Exited vehicles are left out.
std::vector<VehicleState> vehicles_at_tick(const Yard& yard, const Snapshot& snapshot);

/// True when the snapshot lists `vehicle` as stale.
bool is_stale(const Snapshot& snapshot, VehicleId vehicle);
/// True when the snapshot lists `station` as stale.
bool is_stale_station(const Snapshot& snapshot, StationId station);

/// Road cells (yard indices, ascending) where a stale vehicle may be from now on, given its
/// last agreed state: that cell and every cell one move from it, or the station's exit for
/// a vehicle in a bay, or the entrance for one waiting outside. One move is enough because a
/// vehicle listed as stale holds still until it is not (VehicleAgent::decide): after its
/// last agreed state it can have decided one move at most, the one nobody heard of in time.
std::vector<int> stale_cells(const Yard& yard, const VehicleState& last_agreed);

/// The state of `vehicle` in the snapshot, or nullptr.
const VehicleState* find_vehicle(const std::vector<VehicleState>& sorted, VehicleId vehicle);

/// True when `status` admits `vehicle`.
bool admits(const StationStatus& status, VehicleId vehicle, std::int16_t* bay = nullptr);

/// Head of the queue outside the entrance: the earliest arrival, lowest id on ties.
const VehicleState* outside_queue_head(const std::vector<VehicleState>& vehicles);

}  // namespace yard::core
