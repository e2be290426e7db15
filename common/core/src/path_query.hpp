#pragma once
/// The Space-Time A* query both orchestrated planners make for a vehicle. Pure.

#include "yard/core/orchestrated.hpp"
#include "yard/core/snapshot.hpp"
#include "yard/core/space_time_astar.hpp"

namespace yard::core {

/// The query for `v`'s path to `target` in the plan made from snapshot `s` (for tick
/// s.tick): from its road cell, or onto the road from its station's exit or the entrance;
/// inside the target at s.tick when its station admits `v` already, else once its gate can.
PathQuery path_query(const Yard& yard, const Snapshot& s, const OrchestratedConfig& config, const VehicleState& v,
                     StationId target);

}  // namespace yard::core
