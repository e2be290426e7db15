#pragma once
/// Greedy station assignment, steps 1-4 of the paper, in priority order.

#include <vector>

#include "yard/core/messages.hpp"

namespace yard::core {

struct AssignmentRequest {
  VehicleId vehicle = 0;
  int from_cell = 0;    ///< road cell index distances are measured from
  int extra_ticks = 0;  ///< ticks before the vehicle is at from_cell (1 when leaving a bay)
  TaskMask remaining = kAllTasks;
  bool failed_inspection = false;
  StationId previous = kNoStation;  ///< assignment of the last plan
  StationId inside = kNoStation;    ///< station the vehicle is in, if any
  bool committed = false;           ///< admitted by, or asking, `previous`: keeps it, already counted
};

struct Assignment {
  VehicleId vehicle = 0;
  /// A station, kToExit, or kNoStation when every place is full: the vehicle is stranded.
  StationId target = kNoStation;
};

/// Stations whose prerequisites `remaining` meets: any of charging, inspection, cleaning
/// still to do; loading only when it is the last task.
std::vector<StationKind> eligible_kinds(TaskMask remaining);

/// The station of one of `kinds` with room (`used[s]` below its capacity) whose gate is
/// nearest by road from `from_cell`, ties to the lower id; kNoStation when none has room or
/// none is reachable.
StationId nearest_station_with_room(const Yard& yard, int from_cell, const std::vector<StationKind>& kinds,
                                    const std::vector<int>& used);

/// Assigns every request, highest priority first. `used[s]` counts the vehicles already
/// holding a place at station s (inside, admitted or committed); it is updated in place.
std::vector<Assignment> assign_stations(const Yard& yard, const std::vector<AssignmentRequest>& in_priority_order,
                                        std::vector<int>& used);

/// Steps 1-4 read literally (Model::paper): each vehicle in turn, highest priority first,
/// keeps its previous task station if it still has room after the vehicles before it, else
/// takes the nearest eligible station with room, else parking. So a newcomer with a higher
/// score may take the place of a vehicle already driving there. Vehicles admitted or asking
/// at a gate (`committed`) keep their station. `used` as for assign_stations.
std::vector<Assignment> assign_stations_literally(const Yard& yard,
                                                  const std::vector<AssignmentRequest>& in_priority_order,
                                                  std::vector<int>& used);

}  // namespace yard::core
