#include "yard/planner/plan.hpp"

#include "fluid_parts.hpp"
#include "free_order.hpp"
#include "hold_bay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "yard/core/units.hpp"

namespace yard::planner {
namespace {

using core::StationKind;
using fluid::kDrained;
using fluid::kStepMinutes;
using fluid::task_time;

void check(const core::Yard& yard, const PlanRequest& r) {
  if (r.demand < 0) throw std::invalid_argument("[yard::planner::plan] demand must not be negative");
  if (!(r.window_minutes > 0.0)) throw std::invalid_argument("[yard::planner::plan] the window must be positive");
  if (!(r.inspection_failure_rate >= 0.0 && r.inspection_failure_rate < 1.0)) {
    throw std::invalid_argument("[yard::planner::plan] the inspection failure rate must be in [0, 1)");
  }
  for (StationKind kind :
       {StationKind::charging, StationKind::inspection, StationKind::cleaning, StationKind::loading}) {
    if (yard.capacity_of(kind) <= 0) {
      throw std::invalid_argument(std::string("[yard::planner::plan] the yard has no ") + core::to_string(kind) +
                                  " bays");
    }
  }
}

/// Integration steps enough for the drain: the window, the bottleneck's work at its bound
/// twice over, and a day on top; the fluid stops earlier once it is empty.
std::size_t step_limit(const PlanRequest& r, double bound_per_hour) {
  const double minutes = r.window_minutes + 2.0 * 60.0 * r.demand / bound_per_hour + 24.0 * 60.0;
  return static_cast<std::size_t>(minutes / kStepMinutes) + 1;
}

/// Integrates `Fluid` over the run and reads the forecast off it; `f` comes with the
/// bottleneck, its bound and the load filled in.
template <class Fluid>
PlanForecast forecast(const core::Yard& yard, const PlanRequest& request, PlanForecast f, std::size_t limit) {
  Fluid fluid(yard, request, limit);
  // Only the policies that let everyone in can strand a vehicle.
  const bool admit_all =
      request.policy == core::PolicyKind::isolated || request.policy == core::PolicyKind::orchestrated;
  const double exitable = request.demand * (1.0 - request.inspection_failure_rate);
  const auto window_steps = static_cast<std::size_t>(std::lround(request.window_minutes / kStepMinutes));
  const double arrival_rate = request.demand / request.window_minutes;
  const double service_rate = f.bound_per_hour / 60.0;
  const double parking = yard.capacity_of(StationKind::parking);
  const std::optional<double> waiting_room = request.policy == core::PolicyKind::isolated
                                                 ? fluid::isolated_waiting_room(yard)
                                                 : std::optional<double>(parking);
  const double bottleneck_cv2 = task_time(f.bottleneck).squared_cv;
  fluid::RiskMeter risk;
  std::array<double, core::kStationKindCount> bay_minutes{};
  double last_exit_minutes = 0.0;
  std::size_t n = 0;
  for (; n < limit; ++n) {
    fluid.step(n);
    if (n + 1 == window_steps) f.exited_in_window = fluid.exited();
    const double remaining = exitable - fluid.exited();
    // The number still to leave is Poisson-like: the last exit is after t with chance 1 - e^-m(t).
    last_exit_minutes += (1.0 - std::exp(-std::max(0.0, remaining))) * kStepMinutes;
    std::array<double, core::kStationKindCount> busy_by_kind{};
    std::array<double, core::kStationKindCount> waiting_by_kind{};
    fluid.add_occupancy(busy_by_kind, waiting_by_kind);
    for (std::size_t k = 0; k < waiting_by_kind.size(); ++k) {
      bay_minutes[k] += busy_by_kind[k] * kStepMinutes;
      f.kinds[k].peak_waiting = std::max(f.kinds[k].peak_waiting, waiting_by_kind[k]);
    }
    const double waiting = fluid.waiting_inside();
    bay_minutes[static_cast<std::size_t>(StationKind::parking)] += std::min(waiting, parking) * kStepMinutes;
    f.kinds[static_cast<std::size_t>(StationKind::parking)].peak_waiting =
        std::max(f.kinds[static_cast<std::size_t>(StationKind::parking)].peak_waiting, waiting);
    f.peak_outside = std::max(f.peak_outside, fluid.outside());
    f.peak_in_yard = std::max(f.peak_in_yard, fluid.in_yard());
    if (admit_all && waiting_room) {
      risk.add(waiting, *waiting_room, n < window_steps ? arrival_rate : 0.0, service_rate, bottleneck_cv2);
    }
    if (n >= window_steps && remaining < kDrained) break;
  }
  const double first_arrival_minutes = request.demand > 0 ? request.window_minutes / request.demand : 0.0;
  f.exited = fluid.exited();
  f.last_exit_hours = last_exit_minutes / 60.0;
  f.throughput_window = f.exited_in_window / (request.window_minutes / 60.0);
  const double drain_hours = (last_exit_minutes - first_arrival_minutes) / 60.0;
  f.throughput_drain = f.exited > 0.0 && drain_hours > 0.0 ? f.exited / drain_hours : 0.0;
  for (int k = 0; k < core::kStationKindCount; ++k) {
    auto& kf = f.kinds[static_cast<std::size_t>(k)];
    const auto kind = static_cast<StationKind>(k);
    kf.capacity = yard.capacity_of(kind);
    kf.bound_per_hour = kind == StationKind::parking ? 0.0 : core::bound_per_hour(yard, kind);
    if (kf.capacity > 0 && last_exit_minutes > 0.0) {
      kf.utilization = bay_minutes[static_cast<std::size_t>(k)] / (kf.capacity * last_exit_minutes);
    }
  }
  if (admit_all) {
    f.failure_risk = risk.risk;
    if (request.policy != core::PolicyKind::isolated) {
      f.failure_basis = "vehicles waiting for a bay against the parking bays, at their worst moment";
    } else if (waiting_room) {
      f.failure_basis = "vehicles waiting for a bay against the parking bays their laps end at, at their worst moment";
    } else {
      f.failure_basis = "none: the lanes into parking cannot bring vehicles as fast as their dwells end";
    }
  } else {
    f.failure_basis = "none: the gate admits a vehicle only with a place for it to wait";
  }
  return f;
}

}  // namespace

PlanForecast plan(const core::Yard& yard, const PlanRequest& request) {
  check(yard, request);
  PlanForecast f;
  f.bottleneck = core::bottleneck_kind(yard);
  f.bound_per_hour = core::bound_per_hour(yard, f.bottleneck);
  f.load = request.demand / (request.window_minutes / 60.0) / f.bound_per_hour;
  const std::size_t limit = step_limit(request, f.bound_per_hour);
  if (request.policy == core::PolicyKind::adaptive) return forecast<fluid::HoldBayYard>(yard, request, f, limit);
  return forecast<fluid::FreeOrderYard>(yard, request, f, limit);
}

}  // namespace yard::planner
