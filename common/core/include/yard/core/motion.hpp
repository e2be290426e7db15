#pragma once
/// How a vehicle's state moves from one tick to the next under a decided move: entering a
/// station that admits it, leaving the yard, following a broadcast path, asking a gate for
/// admission. Every policy moves its vehicles through these functions only, so that the
/// rules the world referees are written once. Pure functions of their arguments.

#include "yard/core/messages.hpp"
#include "yard/core/snapshot.hpp"
#include "yard/core/space_time_astar.hpp"

namespace yard::core {

/// Moves `vehicle` (a state of tick k with the events applied) to `next` at tick k and
/// applies what happens there: entering an admitting station, leaving the yard, or staying
/// at a gate that did not admit (flagged for re-planning). `next` is kOffRoad to stay
/// inside, outside or at the gate.
VehicleState advance_vehicle(const Yard& yard, const Snapshot& snapshot, const VehicleState& vehicle, Cell next);

/// Takes the next step of the vehicle's broadcast path (or stays where it is when the path
/// is empty) and updates its entry request.
VehicleState follow_path(const Yard& yard, const Snapshot& snapshot, const VehicleState& vehicle);

/// Puts a planned vehicle on its new path: `planned` (assignment, priority and plan hash
/// already set) takes the first position of `plan` at tick k, keeps the rest as its
/// broadcast path, is flagged blocked when the plan falls short of its target, and updates
/// its entry request. `current` is its state before planning.
VehicleState take_planned_path(const Yard& yard, const Snapshot& snapshot, const VehicleState& current,
                               VehicleState planned, const PathPlan& plan);

/// Asks the assigned station for admission from the tick before the vehicle reaches its
/// gate, and withdraws the request otherwise; `request_since` records when it was first made.
void update_entry_request(const Yard& yard, VehicleState& vehicle, Tick tick);

/// Reserves in `table` the rest of `vehicle`'s committed path as planned for tick `tick` on:
/// its road cell at tick-1, every road cell at its tick, the last road cell one tick more when
/// the path leaves the road there (a gate or the exit), and a hold at the end of a path that
/// ends on the road.
void reserve_committed_path(const Yard& yard, const VehicleState& vehicle, Tick tick, ReservationTable& table);

/// True when `vehicle` is at its station's gate and listed as admitted: it enters this tick.
bool entering_now(const Snapshot& snapshot, const VehicleState& vehicle);

}  // namespace yard::core
