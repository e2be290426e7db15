#pragma once
/// The capacity planner: what a yard will do at a demand, predicted without simulating a
/// vehicle. It integrates a fluid model of the yard (docs/sizing.md): arrivals as a rate over
/// the window, each task kind a pool of bays whose entries leave after Table I's task time
/// distribution (a many-server fluid queue) with the free-road driving between them, the
/// route each policy gives its vehicles (under adaptive its task order and the streams that
/// take the bottleneck early; under the others, the nearest kind a vehicle still needs with
/// room), the wait random arrivals meet below saturation, and the admission, waiting and
/// ordering rules of each policy. It
/// reads only the yard file, Table I and the policy: nothing is fitted to simulation output.
/// Pure functions of their inputs; safe to call from any thread.

#include <array>
#include <cstdint>
#include <string>

#include "yard/core/messages.hpp"
#include "yard/core/yard.hpp"

namespace yard::planner {

struct PlanRequest {
  int demand = 0;  ///< vehicles arriving in the window (Poisson, as the world draws them)
  core::PolicyKind policy = core::PolicyKind::adaptive;
  double window_minutes = 300.0;           ///< arrival window (the paper's five hours)
  double inspection_failure_rate = 0.005;  ///< share of vehicles that fail inspection and stay
};

/// What one task kind does over the run, by the fluid model.
struct KindForecast {
  int capacity = 0;             ///< bays of this kind in the yard
  double bound_per_hour = 0.0;  ///< capacity over Table I's mean task time
  double utilization = 0.0;     ///< share of its bay-time taken, from time 0 to the last exit
  double peak_waiting = 0.0;    ///< most vehicles waiting for a bay of this kind at once
};

/// Predicted means over runs of the request, in the units of the run summary.
struct PlanForecast {
  double throughput_window = 0.0;  ///< vehicles out in the window per window hour
  double throughput_drain = 0.0;   ///< vehicles out per hour from the first arrival to the last exit
  double exited_in_window = 0.0;   ///< vehicles
  double exited = 0.0;             ///< vehicles out by the end of the drain
  double last_exit_hours = 0.0;    ///< expected time of the last exit, from the start of the run
  core::StationKind bottleneck = core::StationKind::charging;  ///< the kind with the lowest bound
  double bound_per_hour = 0.0;                                 ///< the bottleneck's bound
  double load = 0.0;          ///< arrival rate over the bound: above 1 the yard is overloaded
  double peak_outside = 0.0;  ///< most vehicles waiting outside the entrance at once
  double peak_in_yard = 0.0;  ///< most vehicles inside at once
  /// Probability that a run ends in facility failure: 0 for the policies whose gate rules it
  /// out (orchestrated-metered, adaptive); for the others, the chance that the vehicles
  /// waiting for a bay outnumber their waiting room at some moment (a Gaussian approximation
  /// of the waiting count around the fluid's, at its worst moment). The room is parking; for
  /// isolated, whose waiting vehicles circle between parking and the road, 0 risk when
  /// parking has more bays than one lane brings back over a dwell (it never fills).
  double failure_risk = 0.0;
  std::string failure_basis;  ///< one sentence on where failure_risk comes from
  /// Indexed by core::StationKind; parking's entry describes vehicles waiting in parking.
  std::array<KindForecast, core::kStationKindCount> kinds{};
};

/// Predicts `request` on `yard`. Throws std::invalid_argument naming the value when the
/// demand is negative, the window not positive, the failure rate outside [0, 1), or a task
/// kind has no bays.
PlanForecast plan(const core::Yard& yard, const PlanRequest& request);

}  // namespace yard::planner
