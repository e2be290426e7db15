#include "hold_bay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "yard/core/adaptive.hpp"

namespace yard::planner::fluid {

HoldBayYard::HoldBayYard(const core::Yard& yard, const PlanRequest& request, std::size_t steps)
    : parking_(yard.capacity_of(StationKind::parking)),
      rate_per_step_(request.demand / request.window_minutes * kStepMinutes),
      window_steps_(static_cast<std::size_t>(std::lround(request.window_minutes / kStepMinutes))),
      failure_rate_(request.inspection_failure_rate),
      exits_(steps + 1, 0.0) {
  const auto order = core::adaptive_task_order(yard);
  streams_.push_back(fluid::stream_of(yard, order, steps));
  // The early stream: vehicles that took the bottleneck ahead of their order (design.md).
  streams_.push_back(fluid::stream_of(yard, early_order(order), steps));
  // And the vehicles done at the first kind that took it before the second.
  streams_.push_back(fluid::stream_of(yard, fluid::early_after_first_order(order), steps));
  streams_.back().entry = 1;
  if (order[2] == StationKind::charging) {
    Pool& charging = streams_[0].pools[2];
    const auto after =
        static_cast<std::size_t>(std::lround(task_time(StationKind::loading).mean_minutes / kStepMinutes));
    charging.by_need.emplace(charging.time.pmf, fluid::PeakOrder{window_steps_, after});
    // Rule 7: the next vehicle sets off before a charge ends and is at the bay as it frees,
    // so the drive in costs the bay nothing.
    charging.steps_in = 1;
    return;
  }
  fluid::order_by_need(yard, streams_[0]);
}

double HoldBayYard::step(std::size_t n) {
  if (n < window_steps_) {
    outside_ += rate_per_step_;
    auto& first = streams_[0].pools[0];
    schedule(first.eligible, n + queueing_delay_steps(first, streams_[0].route.order[0]), rate_per_step_);
  }
  finish_tasks(n);
  measure_inflow(n);
  reach_pools(n);
  move_holding_bays(n);
  exited_ += exits_[n];
  return exits_[n];
}

void HoldBayYard::add_occupancy(std::array<double, core::kStationKindCount>& busy,
                                std::array<double, core::kStationKindCount>& waiting) const {
  for (const auto& stream : streams_) {
    for (std::size_t i = 0; i < stream.pools.size(); ++i) {
      const auto& p = stream.pools[i];
      const auto kind = static_cast<std::size_t>(stream.route.order[i]);
      busy[kind] += p.working + p.done;
      waiting[kind] += p.waiting;
    }
  }
}

double HoldBayYard::waiting_inside() const {
  double w = 0.0;
  for (const auto& stream : streams_)
    for (const auto& p : stream.pools) w += p.waiting;
  return w;
}

void HoldBayYard::finish_tasks(std::size_t n) {
  for (auto& stream : streams_) finish_tasks(n, stream);
}

void HoldBayYard::finish_tasks(std::size_t n, Stream& stream) {
  auto& pools = stream.pools;
  const auto& route = stream.route;
  for (std::size_t i = 0; i < pools.size(); ++i) {
    auto& p = pools[i];
    double ended = p.ends[n];
    p.working -= ended;
    if (route.order[i] == StationKind::inspection) {
      // Failed vehicles stay in parking for good; the fluid counts them out of the circuit.
      failed_ += ended * failure_rate_;
      ended -= ended * failure_rate_;
    }
    if (i + 1 == pools.size()) {
      // Erlang C at every kind for each stream and step: only when someone leaves.
      if (ended > 0.0)
        schedule(exits_, n + static_cast<std::size_t>(route.steps_out) + random_waits_steps(stream), ended);
    } else {
      p.done += ended;
      // A vehicle done here wants the next kind's bay, and may take one once the wait random
      // arrivals meet there is over.
      schedule(pools[i + 1].eligible, n + queueing_delay_steps(pools[i + 1], route.order[i + 1]), ended);
    }
  }
}

void HoldBayYard::reach_pools(std::size_t n) {
  for (auto& stream : streams_) reach_pools(n, stream);
}

void HoldBayYard::reach_pools(std::size_t n, Stream& stream) {
  auto& pools = stream.pools;
  for (std::size_t i = 0; i < pools.size(); ++i) {
    auto& p = pools[i];
    const double reached = p.arrivals[n];
    if (reached <= 0.0) continue;
    p.incoming -= reached;
    if (p.by_need) {
      p.working += reached;  // their task ends were scheduled when the bay was counted
    } else {
      start(p, n, reached);
    }
  }
  for (auto& p : pools) {
    const double ready = p.eligible[n];
    if (ready <= 0.0) continue;
    p.ready += ready;
    if (p.by_need) p.by_need->join(n, ready);
  }
}

std::size_t HoldBayYard::queueing_delay_steps(const Pool& p, StationKind kind) const {
  if (kind != StationKind::loading || waiting_for(kind) > kNegligible) return 0;
  if (p.waiting > kNegligible) return 0;
  const double wait_minutes = fluid::stationary_wait_minutes(p.capacity, p.inflow_per_minute, p.time);
  // Near saturation the stationary wait grows without bound, which a queue that started
  // empty never reaches within a task time; beyond it the fluid's queue takes over.
  return static_cast<std::size_t>(std::lround(std::min(wait_minutes, p.time.mean_minutes) / kStepMinutes));
}

std::size_t HoldBayYard::random_waits_steps(const Stream& stream) const {
  const double arrivals_per_minute = rate_per_step_ / kStepMinutes;
  double minutes = 0.0;
  for (std::size_t i = 0; i + 1 < stream.pools.size(); ++i) {
    const StationKind kind = stream.route.order[i];
    const Pool& p = streams_[0].pools[streams_[0].index_of(kind)];
    if (kind == bottleneck() || arrivals_per_minute * p.time.mean_minutes >= p.capacity) continue;
    minutes += std::min(fluid::stationary_wait_minutes(p.capacity, p.inflow_per_minute, p.time), p.time.mean_minutes);
  }
  return static_cast<std::size_t>(std::lround(std::max(0.0, minutes - fluid_queue_minutes()) / kStepMinutes));
}

double HoldBayYard::fluid_queue_minutes() const {
  const double arrivals_per_minute = std::max(rate_per_step_ / kStepMinutes, kNegligible);
  double minutes = (std::max(0.0, outside_ - rate_per_step_) + waiting_inside()) / arrivals_per_minute;
  for (std::size_t i = 0; i + 1 < streams_[0].pools.size(); ++i) {
    const Pool& p = streams_[0].pools[i];
    minutes += p.ready / std::max(p.inflow_per_minute, kNegligible);
  }
  return minutes;
}

void HoldBayYard::measure_inflow(std::size_t n) {
  for (const StationKind kind : streams_[0].route.order) {
    double reached = 0.0;
    for (const auto& stream : streams_) reached += stream.pools[stream.index_of(kind)].arrivals[n];
    for (auto& stream : streams_) {
      auto& p = stream.pools[stream.index_of(kind)];
      const double alpha = std::min(1.0, kStepMinutes / std::max(p.time.mean_minutes, kStepMinutes));
      p.inflow_per_minute += alpha * (reached / kStepMinutes - p.inflow_per_minute);
    }
  }
}

void HoldBayYard::start(Pool& p, std::size_t n, double vehicles) {
  p.working += vehicles;
  if (p.by_need) {
    schedule_ends(p, n, p.by_need->take(n, vehicles));
    return;
  }
  for (std::size_t j = 0; j < p.time.pmf.size(); ++j) schedule(p.ends, n + 1 + j, vehicles * p.time.pmf[j]);
}

void HoldBayYard::schedule_ends(Pool& p, std::size_t n, const std::vector<double>& by_need) {
  for (std::size_t j = 0; j < by_need.size(); ++j) schedule(p.ends, n + 1 + j, by_need[j]);
}

void HoldBayYard::schedule(std::vector<double>& events, std::size_t at, double vehicles) {
  if (vehicles <= 0.0) return;
  events[std::min(at, events.size() - 1)] += vehicles;
}

void HoldBayYard::move_holding_bays(std::size_t n) {
  const auto& order = streams_[0].route.order;
  for (std::size_t r = order.size(); r-- > 0;) {
    const bool early_first = r != 2 && order[2] == StationKind::charging;
    for (const Source source : {Source::parking, Source::upstream}) {
      for (std::size_t k = 0; k < streams_.size(); ++k) {
        const std::size_t s = early_first ? streams_.size() - 1 - k : k;
        move_into(n, s, streams_[s].index_of(order[r]), source);
      }
    }
  }
  move_circles(n);
  // A done vehicle whose next kind is full gives its bay up for parking when someone waits.
  for (auto& stream : streams_) {
    for (std::size_t i = 0; i + 1 < stream.pools.size(); ++i) {
      auto& p = stream.pools[i];
      auto& next = stream.pools[i + 1];
      const double someone_waits = waiting_for(stream.route.order[i]);
      if (next.ready <= kNegligible || someone_waits <= kNegligible) continue;
      // The places kept for the early streams' vehicles in the bottleneck are theirs alone.
      const bool keeps_a_place = &stream != &streams_[0] && stream.route.order[i] == bottleneck();
      const double kept = keeps_a_place ? 0.0 : kept_for(holders() + claimable_early());
      const double parking_room = std::max(0.0, parking_ - waiting_inside() - kept);
      const double parked = std::min({next.ready, parking_room, someone_waits});
      p.done -= parked;
      next.ready -= parked;
      next.waiting += parked;
    }
  }
}

void HoldBayYard::move_into(std::size_t n, std::size_t s, std::size_t i, Source source) {
  Stream& stream = streams_[s];
  if (i < stream.entry) return;
  Pool& p = stream.pools[i];
  double room = std::max(0.0, p.capacity - occupied(stream.route.order[i]));
  if (source == Source::parking) {
    const double from_parking = std::min(room, p.waiting);
    p.waiting -= from_parking;
    send(n, p, from_parking);
    return;
  }
  // A stream's entry takes from the yard's order: its first pool from outside, a later one
  // from the vehicles done at the pool before it.
  const bool joins = i == stream.entry;
  double& ready = joins ? streams_[0].pools[i].ready : p.ready;
  double& upstream = i == 0 ? outside_ : joins ? streams_[0].pools[i - 1].done : stream.pools[i - 1].done;
  if (s > 0 && joins) {
    const double without_place = std::max(0.0, holders_without_place() - holders());
    room = std::min(room, without_place + std::max(0.0, parking_ - waiting_inside() - kept_for(holders())));
  }
  const double from_upstream = std::min(room, ready);
  ready -= from_upstream;
  upstream -= from_upstream;
  // Those leave the queue they were in for the yard's order's next pool.
  Pool& left = streams_[0].pools[i];
  if (s > 0 && joins && i > 0 && left.by_need && from_upstream > 0.0) left.by_need->take(n, from_upstream);
  if (i == 0) admitted_ += from_upstream;
  send(n, p, from_upstream);
}

void HoldBayYard::send(std::size_t n, Pool& p, double moving) {
  p.incoming += moving;
  const auto reach = n + static_cast<std::size_t>(p.steps_in);
  schedule(p.arrivals, reach, moving);
  if (p.by_need && moving > 0.0) schedule_ends(p, reach, p.by_need->take(n, moving));
}

void HoldBayYard::move_circles(std::size_t n) {
  struct Circle {
    std::size_t length;
    std::array<std::size_t, 3> positions;  ///< in the task order
  };
  // Loading, last in the order, never fills for good: every circle of the other three kinds.
  constexpr std::array<Circle, 5> kCircles{
      {{2, {0, 1, 0}}, {2, {0, 2, 0}}, {2, {1, 2, 0}}, {3, {0, 1, 2}}, {3, {0, 2, 1}}}};
  const auto& order = streams_[0].route.order;
  for (const Circle& c : kCircles) {
    const auto from = [&](std::size_t j) { return order[c.positions[j]]; };
    const auto to = [&](std::size_t j) { return order[c.positions[(j + 1) % c.length]]; };
    double moving = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < c.length; ++j) moving = std::min(moving, done_waiting(from(j), to(j)));
    if (moving <= kNegligible) continue;
    for (std::size_t j = 0; j < c.length; ++j) move_done(n, from(j), to(j), moving);
  }
}

bool HoldBayYard::next_is(const Stream& stream, std::size_t i, StationKind to) {
  return i >= stream.entry && i + 1 < stream.pools.size() && stream.route.order[i + 1] == to;
}

double HoldBayYard::done_waiting(StationKind from, StationKind to) const {
  double done = 0.0;
  for (const Stream& stream : streams_) {
    const std::size_t i = stream.index_of(from);
    if (!next_is(stream, i, to)) continue;
    done += std::min(stream.pools[i].done, stream.pools[i + 1].ready);
  }
  return done;
}

void HoldBayYard::move_done(std::size_t n, StationKind from, StationKind to, double moving) {
  for (Stream& stream : streams_) {
    const std::size_t i = stream.index_of(from);
    if (moving <= 0.0 || !next_is(stream, i, to)) continue;
    const double m = std::min({moving, stream.pools[i].done, stream.pools[i + 1].ready});
    stream.pools[i].done -= m;
    stream.pools[i + 1].ready -= m;
    send(n, stream.pools[i + 1], m);
    moving -= m;
  }
}

double HoldBayYard::holders() const {
  double in_bottleneck = 0.0;
  for (std::size_t s = 1; s < streams_.size(); ++s)
    in_bottleneck += streams_[s].pools[streams_[s].index_of(bottleneck())].occupied();
  return in_bottleneck;
}

double HoldBayYard::claimable_early() const {
  if (streams_.size() < 2) return 0.0;
  const double room = std::max(0.0, yard_capacity(bottleneck()) - occupied(bottleneck()));
  return std::min(room, streams_[0].pools[0].ready + streams_[0].pools[1].ready);
}

double HoldBayYard::occupied(StationKind kind) const {
  double taken = 0.0;
  for (const auto& stream : streams_) taken += stream.pools[stream.index_of(kind)].occupied();
  return taken;
}

double HoldBayYard::waiting_for(StationKind kind) const {
  double waiting = 0.0;
  for (const auto& stream : streams_) {
    const auto& p = stream.pools[stream.index_of(kind)];
    waiting += p.waiting + p.ready;
  }
  return waiting;
}

}  // namespace yard::planner::fluid
