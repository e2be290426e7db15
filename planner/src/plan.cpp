#include "yard/planner/plan.hpp"

#include "fluid_parts.hpp"
#include "free_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "yard/core/adaptive.hpp"
#include "yard/core/units.hpp"

namespace yard::planner {
namespace {

using core::StationKind;
using fluid::early_order;
using fluid::kDrained;
using fluid::kNegligible;
using fluid::kStepMinutes;
using fluid::Pool;
using fluid::Stream;
using fluid::task_time;

/// Where vehicles that take a free bay come from, in the order they get it.
enum class Source {
  parking,   ///< waiting in parking: in the yard the longest, first in Eq. 1's order
  upstream,  ///< done in the previous kind's bays, or outside
};

/// The adaptive policy's fluid: a vehicle moves (from outside, from parking or from its bay)
/// only into a bay counted for it, and holds its bay otherwise; beside the yard's order, two
/// streams take the bottleneck early (docs/sizing.md).
class HoldBayYard {
 public:
  HoldBayYard(const core::Yard& yard, const PlanRequest& request, std::size_t steps)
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

  /// Advances the fluid by one step; returns the vehicles that left the yard in it.
  double step(std::size_t n) {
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

  void add_occupancy(std::array<double, core::kStationKindCount>& busy,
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
  double outside() const { return outside_; }
  double exited() const { return exited_; }
  double failed() const { return failed_; }
  double waiting_inside() const {
    double w = 0.0;
    for (const auto& stream : streams_)
      for (const auto& p : stream.pools) w += p.waiting;
    return w;
  }
  double in_yard() const { return admitted_ - exited_ - failed_; }

 private:
  void finish_tasks(std::size_t n) {
    for (auto& stream : streams_) finish_tasks(n, stream);
  }

  void finish_tasks(std::size_t n, Stream& stream) {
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

  void reach_pools(std::size_t n) {
    for (auto& stream : streams_) reach_pools(n, stream);
  }

  void reach_pools(std::size_t n, Stream& stream) {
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

  /// The wait for a bay that random arrivals meet below saturation, which a fluid does not
  /// have: the pointwise stationary approximation, Allen and Cunneen's GI/G/c wait (Erlang C
  /// times the mean of the squared coefficients of variation) at the recent inflow rate. Once
  /// vehicles queue in the fluid, the fluid's own queue is the wait.
  ///
  /// A delayed vehicle is in no queue, so its kind's bays may idle while it waits. Only
  /// loading has the wait here: vehicles reach loading as their last task ends, at random, and
  /// wait in the bay they are done in, while the kinds before it are fed from buffers (bays and
  /// parking, the bottleneck also early, design.md, rule 2), where a delay would take away
  /// capacity the yard does not lose; their waits lengthen the drive out (random_waits_steps).
  std::size_t queueing_delay_steps(const Pool& p, StationKind kind) const {
    if (kind != StationKind::loading || waiting_for(kind) > kNegligible) return 0;
    if (p.waiting > kNegligible) return 0;
    const double wait_minutes = fluid::stationary_wait_minutes(p.capacity, p.inflow_per_minute, p.time);
    // Near saturation the stationary wait grows without bound, which a queue that started
    // empty never reaches within a task time; beyond it the fluid's queue takes over.
    return static_cast<std::size_t>(std::lround(std::min(wait_minutes, p.time.mean_minutes) / kStepMinutes));
  }

  /// The waits random arrivals meet below saturation at the kinds before loading, which the
  /// fluid does not have: at each, Allen and Cunneen's GI/G/c wait at its recent inflow, at
  /// most its mean task time (as at loading). They lengthen a vehicle's stay, so they are
  /// added to its drive out; they take no bay, since those kinds are fed from buffers
  /// (queueing_delay_steps). A vehicle that waited at random waits that much less in the
  /// fluid's own queue, so the sum counts only beyond that queue's wait. Left out: the
  /// bottleneck, which vehicles take early (design.md, rule 2) and, when it is charging,
  /// reach as a bay frees (rule 7) (counted, it puts the window 9 % low at 0.9 of the bound
  /// on the generated yards, docs/history.md), and any kind offered its bound or more, a
  /// bottleneck too, whose queue is the fluid's and no stationary one.
  std::size_t random_waits_steps(const Stream& stream) const {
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

  /// How long the fluid's own queue holds a vehicle, by Little's law: those outside beyond
  /// this step's arrivals and those in parking at the arrival rate, those done before loading
  /// and ready to move on at the rate into their next kind.
  double fluid_queue_minutes() const {
    const double arrivals_per_minute = std::max(rate_per_step_ / kStepMinutes, kNegligible);
    double minutes = (std::max(0.0, outside_ - rate_per_step_) + waiting_inside()) / arrivals_per_minute;
    for (std::size_t i = 0; i + 1 < streams_[0].pools.size(); ++i) {
      const Pool& p = streams_[0].pools[i];
      minutes += p.ready / std::max(p.inflow_per_minute, kNegligible);
    }
    return minutes;
  }

  /// Follows each kind's inflow, over every stream, over about its mean task time.
  void measure_inflow(std::size_t n) {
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

  void start(Pool& p, std::size_t n, double vehicles) {
    p.working += vehicles;
    if (p.by_need) {
      schedule_ends(p, n, p.by_need->take(n, vehicles));
      return;
    }
    for (std::size_t j = 0; j < p.time.pmf.size(); ++j) schedule(p.ends, n + 1 + j, vehicles * p.time.pmf[j]);
  }

  static void schedule_ends(Pool& p, std::size_t n, const std::vector<double>& by_need) {
    for (std::size_t j = 0; j < by_need.size(); ++j) schedule(p.ends, n + 1 + j, by_need[j]);
  }

  static void schedule(std::vector<double>& events, std::size_t at, double vehicles) {
    if (vehicles <= 0.0) return;
    events[std::min(at, events.size() - 1)] += vehicles;
  }

  /// The next place is counted before anyone moves, downstream kinds first so
  /// that the bays they free are offered upstream in the same step. At the bottleneck the
  /// vehicles in their order go before the early ones (design.md, rule 2); at the other
  /// kinds, when the bottleneck is charging, the early ones go first: charged already, they
  /// top Eq. 1's battery term (at loading, where everyone is charged, the same order fits
  /// the simulation better than the other one). Vehicles waiting in parking go first, over
  /// every stream (in the yard the longest, they top Eq. 1's overtime term), then the vehicles
  /// done in the previous kind's bays (or outside, for a stream's first kind).
  void move_holding_bays(std::size_t n) {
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

  /// Counts places of pool i of stream s for the vehicles from `source` and sends them on
  /// their way. A stream's entry pool takes from the yard's order: its first pool from
  /// outside (the arrivals that may take a bay, which the early stream shares), the later
  /// entry of the stream early after the first kind from the vehicles done at that kind. All
  /// but one of the bottleneck's bays may hold early vehicles; beyond that an early vehicle
  /// enters only while parking has a place to keep for it.
  void move_into(std::size_t n, std::size_t s, std::size_t i, Source source) {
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

  /// Counts a bay of pool p for `moving` vehicles and schedules their arrival there.
  void send(std::size_t n, Pool& p, double moving) {
    p.incoming += moving;
    const auto reach = n + static_cast<std::size_t>(p.steps_in);
    schedule(p.arrivals, reach, moving);
    if (p.by_need && moving > 0.0) schedule_ends(p, reach, p.by_need->take(n, moving));
  }

  /// Rule 6: vehicles done in their bays that wait on each other in a circle of kinds (each
  /// for the kind the next one holds) change places at once, as many as the circle's
  /// thinnest wait.
  void move_circles(std::size_t n) {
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

  /// Vehicles done in bays of `from` whose next kind is `to`, over every stream.
  double done_waiting(StationKind from, StationKind to) const {
    double done = 0.0;
    for (const Stream& stream : streams_) {
      const std::size_t i = stream.index_of(from);
      if (i < stream.entry || i + 1 >= stream.pools.size() || stream.route.order[i + 1] != to) continue;
      done += std::min(stream.pools[i].done, stream.pools[i + 1].ready);
    }
    return done;
  }

  /// Moves `moving` of those vehicles into bays of `to`, from each stream in turn.
  void move_done(std::size_t n, StationKind from, StationKind to, double moving) {
    for (Stream& stream : streams_) {
      const std::size_t i = stream.index_of(from);
      if (moving <= 0.0 || i < stream.entry || i + 1 >= stream.pools.size() || stream.route.order[i + 1] != to)
        continue;
      const double m = std::min({moving, stream.pools[i].done, stream.pools[i + 1].ready});
      stream.pools[i].done -= m;
      stream.pools[i + 1].ready -= m;
      send(n, stream.pools[i + 1], m);
      moving -= m;
    }
  }

  /// The early streams' vehicles in (or counted for) the bottleneck's bays.
  double holders() const {
    double in_bottleneck = 0.0;
    for (std::size_t s = 1; s < streams_.size(); ++s)
      in_bottleneck += streams_[s].pools[streams_[s].index_of(bottleneck())].occupied();
    return in_bottleneck;
  }

  /// How many early vehicles the bottleneck's bays hold without a parking place kept: all but one.
  double holders_without_place() const { return std::max(0.0, yard_capacity(bottleneck()) - 1.0); }

  /// Parking places kept for `early` vehicles in the bottleneck: those beyond holders_without_place().
  double kept_for(double early) const { return std::max(0.0, early - holders_without_place()); }

  StationKind bottleneck() const { return streams_[0].route.order[2]; }

  /// Free bottleneck bays that vehicles may take early: the policy counts those claims, and
  /// the parking places kept for them, before a done vehicle's move to parking (design.md,
  /// rule 2), so parking that a bottleneck bay freed goes to them first.
  double claimable_early() const {
    if (streams_.size() < 2) return 0.0;
    const double room = std::max(0.0, yard_capacity(bottleneck()) - occupied(bottleneck()));
    return std::min(room, streams_[0].pools[0].ready + streams_[0].pools[1].ready);
  }

  double yard_capacity(StationKind kind) const { return streams_[0].pools[streams_[0].index_of(kind)].capacity; }

  /// Bays of `kind` taken or counted, over every stream.
  double occupied(StationKind kind) const {
    double taken = 0.0;
    for (const auto& stream : streams_) taken += stream.pools[stream.index_of(kind)].occupied();
    return taken;
  }

  /// Vehicles that want a bay of `kind` next: in parking or done before it, over every stream.
  double waiting_for(StationKind kind) const {
    double waiting = 0.0;
    for (const auto& stream : streams_) {
      const auto& p = stream.pools[stream.index_of(kind)];
      waiting += p.waiting + p.ready;
    }
    return waiting;
  }

  double parking_;
  double rate_per_step_;
  std::size_t window_steps_;
  double failure_rate_;
  std::vector<Stream> streams_;  ///< the yard's order; under adaptive also the two early streams
  std::vector<double> exits_;
  double outside_ = 0.0;
  double admitted_ = 0.0;
  double exited_ = 0.0;
  double failed_ = 0.0;
};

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
  if (request.policy == core::PolicyKind::adaptive) return forecast<HoldBayYard>(yard, request, f, limit);
  return forecast<fluid::FreeOrderYard>(yard, request, f, limit);
}

}  // namespace yard::planner
