#pragma once
/// Circles of waits among vehicles that stay in their places (the adaptive policy's rule 6,
/// docs/design.md): the search for them and the planning of a circle's paths. Pure functions
/// of their arguments; the planner and table passed in belong to the calling thread.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "yard/core/space_time_astar.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

/// A vehicle that holds a place of kind `holds` and waits for a place of kind `wants`.
struct WaitingVehicle {
  StationKind holds;
  StationKind wants;
};

/// For each vehicle of `waiting` in order, not yet moved, finds the shortest circle through it
/// (positions into `waiting`, that vehicle first, each followed by one whose place is of the
/// kind it wants) and calls `try_move` with it; the vehicles of a circle it moved (returned
/// true) are left out of later circles. Returns at once unless the kinds close a circle.
void for_each_circle_of_waits(const std::vector<WaitingVehicle>& waiting,
                              const std::function<bool(const std::vector<std::size_t>&)>& try_move);

/// Plans the queries of a circle's vehicles (each into the place of the next one) one after
/// another into `table`, trying each as the first planned, and returns the first set of plans
/// in which every path arrives and each vehicle is on the road at least two ticks before the
/// one taking its place is inside (the station sees the place free the tick after, from the
/// states of the tick before, and admits at its gate the tick after that). Otherwise puts
/// `table` back as it was and returns nullopt. `expansions` accumulates every search's cost.
std::optional<std::vector<PathPlan>> plan_circle(const Yard& yard, const std::vector<PathQuery>& queries,
                                                 SpaceTimeAStar& astar, ReservationTable& table,
                                                 std::size_t& expansions);

}  // namespace yard::core
