#include "fluid_parts.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "yard/core/units.hpp"

namespace yard::planner::fluid {

using core::StationKind;

namespace {

/// Capacity-weighted mean over the stations of `from` of the drive to the nearest station
/// of `to` (the exit when `to` is empty), plus the two moves through a gate and a bay.
int mean_drive_ticks(const core::Yard& yard, const std::vector<int>& from_cells, const std::vector<int>& weights,
                     std::optional<StationKind> to) {
  double total = 0.0;
  double weight = 0.0;
  for (std::size_t i = 0; i < from_cells.size(); ++i) {
    int best = core::kUnreachable;
    if (to) {
      for (core::StationId id : yard.stations_of(*to))
        best = std::min(best, yard.distance_to_gate(id, from_cells[i]) + 2);
    } else {
      best = yard.distance_to_exit(from_cells[i]) + 1;
    }
    total += static_cast<double>(weights[i]) * best;
    weight += weights[i];
  }
  return static_cast<int>(std::lround(total / weight));
}

}  // namespace

int steps_from_ticks(int ticks) {
  return std::max(1, static_cast<int>(std::lround(core::seconds_from_ticks(ticks) / 60.0 / kStepMinutes)));
}

int drive_steps(const core::Yard& yard, std::optional<StationKind> from, std::optional<StationKind> to) {
  return steps_from_ticks(drive_ticks(yard, from, to));
}

int drive_ticks(const core::Yard& yard, std::optional<StationKind> from, std::optional<StationKind> to) {
  std::vector<int> cells;
  std::vector<int> weights;
  if (from) {
    for (core::StationId id : yard.stations_of(*from)) {
      cells.push_back(yard.index(yard.station(id).exit));
      weights.push_back(yard.station(id).capacity);
    }
  } else {
    cells.push_back(yard.index(yard.entrance()));
    weights.push_back(1);
  }
  return mean_drive_ticks(yard, cells, weights, to);
}

Route route_of(const core::Yard& yard, const std::array<StationKind, 4>& order) {
  Route r;
  r.order = order;
  std::vector<int> cells{yard.index(yard.entrance())};
  std::vector<int> weights{1};
  for (std::size_t i = 0; i < r.order.size(); ++i) {
    r.steps_in[i] = steps_from_ticks(mean_drive_ticks(yard, cells, weights, r.order[i]));
    cells.clear();
    weights.clear();
    for (core::StationId id : yard.stations_of(r.order[i])) {
      cells.push_back(yard.index(yard.station(id).exit));
      weights.push_back(yard.station(id).capacity);
    }
  }
  r.steps_out = steps_from_ticks(mean_drive_ticks(yard, cells, weights, std::nullopt));
  return r;
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

TaskTime task_time(StationKind kind) {
  const double mean = core::mean_service_minutes(kind);
  const double sd = kind == StationKind::charging ? 30.0 : 2.0;
  const double high = kind == StationKind::charging ? 120.0 : mean + 8.0 * sd;
  const double low_mass = normal_cdf((0.0 - mean) / sd);
  const double mass = normal_cdf((high - mean) / sd) - low_mass;
  TaskTime t;
  double m1 = 0.0;
  double m2 = 0.0;
  for (double from = 0.0; from < high; from += kStepMinutes) {
    const double to = std::min(high, from + kStepMinutes);
    const double p = (normal_cdf((to - mean) / sd) - normal_cdf((from - mean) / sd)) / mass;
    const double mid = 0.5 * (from + to);
    t.pmf.push_back(p);
    m1 += p * mid;
    m2 += p * mid * mid;
  }
  t.mean_minutes = m1;
  t.squared_cv = (m2 - m1 * m1) / (m1 * m1);
  return t;
}

namespace {

/// Erlang C: the chance that a Poisson arrival to `servers` exponential servers offered
/// `offered` Erlangs (below `servers`) waits.
double erlang_c(int servers, double offered) {
  double term = 1.0;  // offered^k / k!
  double below = 0.0;
  for (int k = 0; k < servers; ++k) {
    below += term;
    term *= offered / (k + 1);
  }
  const double rho = offered / servers;
  return term / (1.0 - rho) / (below + term / (1.0 - rho));
}

/// Mean number in a GI/G/c system at utilization rho: those in service and Allen and
/// Cunneen's queue.
double in_system_at(int servers, double rho, double variability) {
  const double queue = erlang_c(servers, servers * rho) * rho / (1.0 - rho) * variability;
  return servers * rho + queue;
}

}  // namespace

double stationary_wait_minutes(int bays, double inflow_per_minute, const TaskTime& time) {
  const double service_rate = 1.0 / time.mean_minutes;  // per bay, per minute
  const double offered = inflow_per_minute / service_rate;
  if (offered <= 0.0 || offered >= bays) return 0.0;
  return erlang_c(bays, offered) / (bays * service_rate - inflow_per_minute) * (1.0 + time.squared_cv) / 2.0;
}

double busy_share(int servers, double in_system, double arrival_cv2, double service_cv2) {
  const double variability = (arrival_cv2 + service_cv2) / 2.0;
  if (servers <= 0 || in_system <= 0.0) return 0.0;
  double low = 0.0;
  double high = 1.0;
  for (int i = 0; i < 48; ++i) {
    const double mid = 0.5 * (low + high);
    (in_system_at(servers, mid, variability) < in_system ? low : high) = mid;
  }
  return low;
}

Stream stream_of(const core::Yard& yard, const std::array<core::StationKind, 4>& order, std::size_t steps) {
  Stream stream{route_of(yard, order)};
  for (std::size_t i = 0; i < stream.pools.size(); ++i) {
    Pool& p = stream.pools[i];
    p.capacity = yard.capacity_of(order[i]);
    p.time = task_time(order[i]);
    p.steps_in = stream.route.steps_in[i];
    p.ends.assign(steps + 1, 0.0);
    p.arrivals.assign(steps + 1, 0.0);
    p.eligible.assign(steps + 1, 0.0);
  }
  return stream;
}

void order_by_need(const core::Yard& yard, Stream& stream) {
  auto& pools = stream.pools;
  double upstream_minutes = 0.0;
  for (std::size_t i = 0; i < pools.size(); ++i) {
    upstream_minutes += pools[i].steps_in * kStepMinutes;
    if (stream.route.order[i] == core::StationKind::charging) {
      const double circuit_minutes = core::seconds_from_ticks(yard.expected_circuit_travel_ticks()) / 60.0 + 110.0;
      const double old_after = std::max(0.0, circuit_minutes - upstream_minutes) / kStepMinutes;
      pools[i].by_need.emplace(pools[i].time.pmf, static_cast<std::size_t>(old_after));
      return;
    }
    upstream_minutes += pools[i].time.mean_minutes;
  }
}

std::optional<double> isolated_waiting_room(const core::Yard& yard) {
  const double parking = yard.capacity_of(StationKind::parking);
  const double lane_per_minute = 0.5 * 60.0 / core::kTickSeconds;
  if (parking > lane_per_minute * task_time(StationKind::parking).mean_minutes) return std::nullopt;
  return parking;
}

void RiskMeter::add(double waiting, double parking, double arrival_rate, double service_rate, double squared_cv) {
  if (waiting <= 0.5) return;
  variance += (arrival_rate + service_rate * squared_cv) * kStepMinutes;
  const double z = (waiting - parking - 0.5) / std::sqrt(variance);
  risk = std::max(risk, normal_cdf(z));
}

}  // namespace yard::planner::fluid
