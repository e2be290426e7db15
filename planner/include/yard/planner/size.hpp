#pragma once
/// Sizing a yard: the fewest bays to add to a base yard so that the planner's forecast meets
/// a target. Bays are added to the map beside a station's own bays, on blocked cells, so
/// roads, gates and every distance stay as they were. Pure functions; safe from any thread.

#include <array>
#include <optional>
#include <string>

#include "yard/core/yard.hpp"
#include "yard/planner/plan.hpp"

namespace yard::planner {

/// What the yard must do; a target left empty is not asked for.
struct SizeTarget {
  std::optional<double> throughput_window;  ///< vehicles/h in the window, at least
  std::optional<double> throughput_drain;   ///< vehicles/h from first arrival to last exit, at least
  double max_failure_rate = 1.0;            ///< share of runs that may end in facility failure
};

/// By how much `forecast` misses `target`: the sum of the relative shortfalls of the
/// throughputs and of the failure risk above its limit; 0 when it meets the target.
double shortfall(const PlanForecast& forecast, const SizeTarget& target);

/// Adds one bay of `kind` to `spec`: to the station of that kind with the fewest bays that has
/// a blocked cell next to one of its bays (the first such cell in row-major order), raising its
/// capacity. Returns the station's name, or nullopt when no station of the kind has room.
std::optional<std::string> add_bay(core::YardSpec& spec, core::StationKind kind);

struct SizeResult {
  core::YardSpec spec;                               ///< the base yard with the bays added
  std::array<int, core::kStationKindCount> added{};  ///< bays added, by kind
  PlanForecast forecast;                             ///< the planner on `spec`
  bool met = false;                                  ///< the forecast meets the target
  bool stalled = false;  ///< not met, and no added bay (or pair of bays) raised the forecast
};

/// Greedy search: adds, one at a time, the bay whose kind lowers the shortfall most (ties to
/// the lower kind), until the forecast meets `target`, no kind helps, or `max_added_bays` are
/// added; then drops every added bay the target does not need. `base` must be a valid yard.
SizeResult size_yard(const core::YardSpec& base, const PlanRequest& request, const SizeTarget& target,
                     int max_added_bays);

}  // namespace yard::planner
