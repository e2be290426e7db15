#pragma once
/// Charging bays by the tick they free (the adaptive policy's rule 7, docs/design.md). A
/// charge's end is known ahead, since the world draws each vehicle's need at arrival and the
/// state carries it, so the next vehicle can set off before a bay frees and arrive as it
/// does. Pure functions of their arguments.

#include <cstddef>
#include <optional>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/units.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

/// Ticks from a vehicle's first tick on the road to the first tick the one taking its place
/// may be inside: the station's status shows the place free a tick later, and the vehicle
/// asking at the gate is inside the tick after that. One tick less leaves the follower at the
/// gate, its path short of its goal.
inline constexpr Tick kRoadToInsideTicks = 2;

/// Ticks from the end of a charge to the first tick the next vehicle may be inside the bay:
/// the occupant is on the road the tick after its charge ends, then kRoadToInsideTicks.
inline constexpr Tick kHandoverTicks = 1 + kRoadToInsideTicks;

/// The bay that `occupant` (an index into the tick's vehicles) frees at `station` once its
/// charge ends at `charge_end` (the tick its TaskCompletion is for).
struct BayHandover {
  std::size_t occupant = 0;
  StationId station = kNoStation;
  Tick charge_end = 0;
  bool occupant_done = false;  ///< its charge has ended: it leaves as soon as it has a path
  /// The first tick the next vehicle may be inside, if the occupant leaves without waiting.
  [[nodiscard]] Tick free_at() const { return charge_end + kHandoverTicks; }
};

/// For every station of `yard` (indexed by StationId; empty for other kinds than charging),
/// the vehicles inside it at `now`, soonest free first: done occupants first, then by the end
/// of their charge, ties by vehicle id.
std::vector<std::vector<BayHandover>> charging_handovers(const Yard& yard, const std::vector<VehicleState>& vehicles,
                                                         Tick now);

/// The bays a waiting vehicle may take before they free: at each station the first of its
/// `by_station` list after the `covered` ones (taken already), when its occupant is still
/// charging at `now` and has no way out planned yet; soonest first, ties by station.
std::vector<BayHandover> offered_handovers(const std::vector<std::vector<BayHandover>>& by_station,
                                           const std::vector<std::size_t>& covered,
                                           const std::vector<VehicleState>& vehicles, Tick now);

/// The way out of a bay handed over: positions from `now` on (inside until the charge has
/// ended), and the first tick on the road.
struct Departure {
  PathPlan from_now;
  Tick on_road = 0;
};

/// Plans `query` (the occupant of `handover` from its bay to its next place, made at `now`
/// with the planner's horizon) as a way out that starts the tick after the charge ends, within
/// the same horizon from `now`, and reserves it in `table`. nullopt, with nothing reserved,
/// when no complete way out fits. `expansions` accumulates the search's cost.
std::optional<Departure> plan_departure(const Yard& yard, PathQuery query, const BayHandover& handover, Tick now,
                                        SpaceTimeAStar& astar, ReservationTable& table, std::size_t& expansions);

}  // namespace yard::core
