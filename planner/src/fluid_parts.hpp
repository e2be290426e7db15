#pragma once
// Parts of the planner's fluid model: its step, the task time distributions as the world
// draws them, the charging queue in Eq. 1's order or in the adaptive policy's, and the routes,
// pools and streams the fluid is made of. Private to yard::planner.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <iterator>
#include <optional>
#include <vector>

#include "yard/core/yard.hpp"

namespace yard::planner::fluid {

/// Minutes of one integration step: fine against the shortest task's spread (2 min).
constexpr double kStepMinutes = 0.5;
/// Fluid below this many vehicles counts as none in a queue.
constexpr double kNegligible = 1e-9;
/// The drain is over once less than this much of a vehicle is still to leave.
constexpr double kDrained = 1e-4;

double normal_cdf(double z);

/// A circuit through the four kinds with its free-road driving: steps into each kind (from
/// the entrance, then from the previous kind's stations), and from loading to the exit.
struct Route {
  std::array<core::StationKind, 4> order{};
  std::array<int, 4> steps_in{};
  int steps_out = 0;
};

Route route_of(const core::Yard& yard, const std::array<core::StationKind, 4>& order);

/// Steps of a drive of `ticks`: at least one, so that what is scheduled now is handled in a
/// later step.
int steps_from_ticks(int ticks);

/// Steps of the free-road drive from the stations of `from` (capacity-weighted; the entrance
/// when empty) to the nearest station of `to` with the moves through its gate and into a bay
/// (to the exit when empty). At least one step.
int drive_steps(const core::Yard& yard, std::optional<core::StationKind> from, std::optional<core::StationKind> to);
/// The same drive in ticks.
int drive_ticks(const core::Yard& yard, std::optional<core::StationKind> from, std::optional<core::StationKind> to);

/// A task time as the world draws it (Table I's normal, charging truncated to [0, 120] min,
/// the others to non-negative times), binned by step: pmf[j] is the chance that a task
/// started at step n ends at step n + 1 + j.
struct TaskTime {
  std::vector<double> pmf;
  double mean_minutes = 0.0;
  double squared_cv = 0.0;  ///< variance over squared mean
};

TaskTime task_time(core::StationKind kind);

/// Allen and Cunneen's approximation of the mean wait, in minutes, of a GI/G/c queue with
/// `bays` servers fed `inflow_per_minute` vehicles a minute whose service is `time`: Erlang C
/// over c·μ − λ, times (1 + the squared coefficients of variation) / 2. 0 with no inflow or at
/// or past saturation, where no stationary wait exists.
double stationary_wait_minutes(int bays, double inflow_per_minute, const TaskTime& time);

/// The share of `servers` busy when `in_system` vehicles, on average, are in a GI/G/c
/// system (in service or queued) fed at random, with service of squared coefficient of
/// variation `squared_cv`: the stationary relation between the two inverted, which is the
/// pointwise stationary fluid flow approximation of a queue in transition (Wang, Chen and
/// Tipper, 1996). Far below `servers` nearly everyone is served; as the queue grows the share
/// tends to 1.
double busy_share(int servers, double in_system, double arrival_cv2, double service_cv2);

/// The adaptive policy's order at charging: a vehicle that can still leave before the
/// arrival window ends (its charge and `after_steps` more done by `window_end_step`) goes
/// first, shortest need first; then the others, longest need first.
struct PeakOrder {
  std::size_t window_end_step = 0;
  std::size_t after_steps = 0;
};

/// Vehicles that want a charging bay, by charge need, served in the order of Eq. 1 under
/// its default weights: a vehicle past the mean circuit time first, oldest first (the
/// overtime term grows by the second and outweighs the rest within a minute), the others
/// shortest need first (the battery term); or in a PeakOrder. Charge needs are known at
/// arrival; the other task times are drawn when a task starts, so only charging is ordered
/// by them.
class NeedQueue {
 public:
  NeedQueue(std::vector<double> need_pmf, std::size_t old_after_steps)
      : pmf_(std::move(need_pmf)), old_after_(old_after_steps), taken_(pmf_.size(), 0.0), ascending_(bin_indices()) {}
  NeedQueue(std::vector<double> need_pmf, PeakOrder peak)
      : pmf_(std::move(need_pmf)), peak_(peak), taken_(pmf_.size(), 0.0), ascending_(bin_indices()) {}

  void join(std::size_t n, double vehicles) {
    if (vehicles <= 0.0) return;
    std::vector<double> by_need(pmf_.size());
    for (std::size_t j = 0; j < pmf_.size(); ++j) by_need[j] = vehicles * pmf_[j];
    // The peak order does not look at when a vehicle joined: one cohort holds everyone.
    if (peak_ && !cohorts_.empty()) {
      for (std::size_t j = 0; j < pmf_.size(); ++j) cohorts_.front().by_need[j] += by_need[j];
      cohorts_.front().total += vehicles;
      return;
    }
    join_with(n, by_need);
  }

  /// Vehicles queued, over every cohort.
  [[nodiscard]] double total() const {
    double t = 0.0;
    for (const auto& c : cohorts_) t += c.total;
    return t;
  }

  /// Vehicles whose needs are `by_need` (vehicles per need bin) join, as with join(). Cohorts
  /// stay in the order the vehicles came to the yard, which `n` stands for.
  void join_with(std::size_t n, const std::vector<double>& by_need) {
    double total = 0.0;
    for (double v : by_need) total += v;
    if (total <= 0.0) return;
    auto at = cohorts_.end();
    while (at != cohorts_.begin() && std::prev(at)->joined > n) --at;
    if (at != cohorts_.begin() && std::prev(at)->joined == n) {
      Cohort& same = *std::prev(at);  // one cohort per step of arrival
      for (std::size_t j = 0; j < by_need.size(); ++j) same.by_need[j] += by_need[j];
      same.total += total;
      return;
    }
    cohorts_.insert(at, Cohort{n, by_need, total});
  }

  /// Takes `vehicles` out of the queue regardless of its order, the same share of every
  /// cohort and need: those that leave it for a bay of another kind. Returns them by need.
  const std::vector<double>& leave(double vehicles) {
    std::fill(taken_.begin(), taken_.end(), 0.0);
    const double queued = total();
    if (queued <= kNegligible || vehicles <= 0.0) return taken_;
    const double share = std::min(1.0, vehicles / queued);
    for (auto& c : cohorts_) {
      for (std::size_t j = 0; j < c.by_need.size(); ++j) {
        taken_[j] += c.by_need[j] * share;
        c.by_need[j] -= c.by_need[j] * share;
      }
      c.total -= c.total * share;
    }
    return taken_;
  }

  /// Takes `vehicles` (no more than have joined) in priority order; returns them by need bin.
  const std::vector<double>& take(std::size_t n, double vehicles) {
    std::fill(taken_.begin(), taken_.end(), 0.0);
    if (peak_) return take_in_peak_order(n, vehicles);
    double left = vehicles;
    std::size_t young = 0;
    for (; young < cohorts_.size() && cohorts_[young].joined + old_after_ <= n && left > kNegligible; ++young) {
      left -= take_share(cohorts_[young], std::min(1.0, left / cohorts_[young].total));
    }
    while (young < cohorts_.size() && cohorts_[young].joined + old_after_ <= n) ++young;
    if (left > kNegligible) left -= take_best_of_whole(ascending_, left, young);
    for (std::size_t j = 0; j < pmf_.size() && left > kNegligible; ++j) left -= take_from_bin(j, left, young);
    while (!cohorts_.empty() && cohorts_.front().total <= kNegligible) cohorts_.pop_front();
    return taken_;
  }

 private:
  struct Cohort {
    std::size_t joined = 0;
    std::vector<double> by_need;
    double total = 0.0;
  };

  const std::vector<double>& take_in_peak_order(std::size_t n, double vehicles) {
    std::vector<std::size_t> bins;
    for (std::size_t j = 0; j < pmf_.size(); ++j) {
      if (n + j + 1 + peak_->after_steps <= peak_->window_end_step) bins.push_back(j);
    }
    for (std::size_t j = pmf_.size(); j-- > 0;) {
      if (n + j + 1 + peak_->after_steps > peak_->window_end_step) bins.push_back(j);
    }
    double left = vehicles - take_best_of_whole(bins, vehicles, 0);
    for (std::size_t j : bins) {
      if (left <= kNegligible) break;
      left -= take_from_bin(j, left, 0);
    }
    return taken_;
  }

  /// A bay that frees takes the first in the order of the m whole vehicles queued, not the
  /// first sliver of the queue's mass as a fluid would: bin j gives the chance that the best
  /// of m draws falls in it, (1 − F_before)^m − (1 − F_through)^m, with F the queue's share up to
  /// it in the order. `vehicles` taken together are m / vehicles draws each. Returns how many
  /// it took (short of `vehicles` where a bin ran out; the caller takes the rest in order).
  double take_best_of_whole(const std::vector<std::size_t>& bins, double vehicles, std::size_t first) {
    double total = 0.0;
    for (std::size_t j : bins) total += mass_of(j, first);
    if (total <= vehicles + kNegligible) return 0.0;
    const double draws = std::max(1.0, total / std::max(1.0, vehicles));
    double before = 0.0;
    double took = 0.0;
    for (std::size_t j : bins) {
      const double mass = mass_of(j, first);
      if (mass <= 0.0) continue;
      const double through = std::min(1.0, before + mass / total);
      const double chance = std::pow(1.0 - before, draws) - std::pow(1.0 - through, draws);
      before = through;
      if (chance > 0.0) took += take_from_bin(j, vehicles * chance, first);
    }
    return took;
  }

  double mass_of(std::size_t j, std::size_t first) const {
    double mass = 0.0;
    for (std::size_t c = first; c < cohorts_.size(); ++c) mass += cohorts_[c].by_need[j];
    return mass;
  }

  /// Takes up to `left` vehicles of need bin j from cohorts `first` on, the same share of
  /// each; returns how many it took.
  double take_from_bin(std::size_t j, double left, std::size_t first) {
    double mass = 0.0;
    for (std::size_t c = first; c < cohorts_.size(); ++c) mass += cohorts_[c].by_need[j];
    if (mass <= 0.0) return 0.0;
    const double share = std::min(1.0, left / mass);
    for (std::size_t c = first; c < cohorts_.size(); ++c) {
      const double t = cohorts_[c].by_need[j] * share;
      cohorts_[c].by_need[j] -= t;
      cohorts_[c].total -= t;
      taken_[j] += t;
    }
    return mass * share;
  }

  double take_share(Cohort& c, double share) {
    double took = 0.0;
    for (std::size_t j = 0; j < pmf_.size(); ++j) {
      const double t = c.by_need[j] * share;
      c.by_need[j] -= t;
      taken_[j] += t;
      took += t;
    }
    c.total -= took;
    return took;
  }

  std::vector<double> pmf_;
  std::size_t old_after_ = 0;
  std::optional<PeakOrder> peak_;
  std::deque<Cohort> cohorts_;
  std::vector<double> taken_;
  std::vector<std::size_t> ascending_;  ///< every need bin, shortest first

  [[nodiscard]] std::vector<std::size_t> bin_indices() const {
    std::vector<std::size_t> bins(pmf_.size());
    for (std::size_t j = 0; j < bins.size(); ++j) bins[j] = j;
    return bins;
  }
};

/// One kind's pool of bays in the fluid: vehicles working, done but still in a bay, waiting
/// inside for a bay, and scheduled events by step.
struct Pool {
  int capacity = 0;
  TaskTime time;
  int steps_in = 0;
  double working = 0.0;
  double done = 0.0;
  double waiting = 0.0;
  double incoming = 0.0;             ///< on the way to a bay counted for them (hold_bay)
  std::vector<double> ends;          ///< tasks ending at each step
  std::vector<double> arrivals;      ///< vehicles reaching this kind at each step
  std::vector<double> eligible;      ///< vehicles that may take a bay from this step on
  double ready = 0.0;                ///< hold_bay: vehicles before this kind that may take a bay
  double inflow_per_minute = 0.0;    ///< recent rate of vehicles reaching this kind
  std::optional<NeedQueue> by_need;  ///< the order of those who want a bay, for charging
  double occupied() const { return working + done + incoming; }
};

/// Vehicles that go round one route, in one pool per kind. Streams of a yard share its bays.
struct Stream {
  Route route;
  std::array<Pool, 4> pools{};
  /// The pool its vehicles join first. The stream that takes the bottleneck after its first
  /// kind joins at the bottleneck (1), from the yard's order's first pool.
  std::size_t entry = 0;
  [[nodiscard]] std::size_t index_of(core::StationKind kind) const {
    return static_cast<std::size_t>(std::find(route.order.begin(), route.order.end(), kind) - route.order.begin());
  }
};

/// A stream round `order` with each pool's bays, task time and drive in, and event arrays
/// for `steps` steps.
Stream stream_of(const core::Yard& yard, const std::array<core::StationKind, 4>& order, std::size_t steps);

/// Orders the charging pool of `stream` by Eq. 1 (NeedQueue). A vehicle joins it after the
/// kinds before charging, so it is past the mean circuit time that much later.
void order_by_need(const core::Yard& yard, Stream& stream);

/// Vehicles waiting for a bay that the isolated baseline holds before one is stranded, or
/// none when its parking never fills. A waiting vehicle parks for the dwell, then drives a lap
/// past its stations' gates back to parking, and is stranded when that lap ends at a full
/// parking. Laps end every few seconds and the dwells are random, so once more vehicles wait
/// than parking has bays, some lap soon ends at a full one: the room is parking, as for
/// orchestrated. But parking stays full only while the laps bring vehicles back as fast as
/// the dwells end, and the laps return along one lane, which passes at most one vehicle every
/// two ticks (a vehicle enters only a cell that was empty the tick before): a parking of more
/// bays than that lane fills over a dwell never fills.
std::optional<double> isolated_waiting_room(const core::Yard& yard);

/// The Gaussian approximation behind failure_risk: the waiting count's variance grows while
/// vehicles wait, by arrivals (Poisson) and by the bottleneck's departures (the task time's
/// squared coefficient of variation), per minute.
struct RiskMeter {
  double variance = 0.0;
  double risk = 0.0;
  void add(double waiting, double parking, double arrival_rate, double service_rate, double squared_cv);
};

/// The adaptive policy's bottleneck taken early: its third kind first, then the other two,
/// then loading.
inline std::array<core::StationKind, 4> early_order(const std::array<core::StationKind, 4>& order) {
  return {order[2], order[0], order[1], order[3]};
}

/// The adaptive policy's bottleneck taken early after the first kind: the first kind, the
/// bottleneck, the second kind, then loading.
inline std::array<core::StationKind, 4> early_after_first_order(const std::array<core::StationKind, 4>& order) {
  return {order[0], order[2], order[1], order[3]};
}

}  // namespace yard::planner::fluid
