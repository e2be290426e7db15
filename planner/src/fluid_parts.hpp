#pragma once
// Parts of the planner's fluid model: its step, the task time distributions as the world
// draws them, and the charging queue in Eq. 1's order. Private to yard::planner.

#include <algorithm>
#include <cstddef>
#include <deque>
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

/// A task time as the world draws it (Table I's normal, charging truncated to [0, 120] min,
/// the others to non-negative times), binned by step: pmf[j] is the chance that a task
/// started at step n ends at step n + 1 + j.
struct TaskTime {
  std::vector<double> pmf;
  double mean_minutes = 0.0;
  double squared_cv = 0.0;  ///< variance over squared mean
};

TaskTime task_time(core::StationKind kind);

/// Vehicles that want a charging bay, by charge need, served in the order of Eq. 1 under
/// its default weights: a vehicle past the mean circuit time first, oldest first (the
/// overtime term grows by the second and outweighs the rest within a minute), the others
/// shortest need first (the battery term). Charge needs are known at arrival; the other
/// task times are drawn when a task starts, so only charging is ordered by them.
class NeedQueue {
 public:
  NeedQueue(std::vector<double> need_pmf, std::size_t old_after_steps)
      : pmf_(std::move(need_pmf)), old_after_(old_after_steps), taken_(pmf_.size(), 0.0) {}

  void join(std::size_t n, double vehicles) {
    if (vehicles <= 0.0) return;
    Cohort c{n, std::vector<double>(pmf_.size()), vehicles};
    for (std::size_t j = 0; j < pmf_.size(); ++j) c.by_need[j] = vehicles * pmf_[j];
    cohorts_.push_back(std::move(c));
  }

  /// Takes `vehicles` (no more than have joined) in priority order; returns them by need bin.
  const std::vector<double>& take(std::size_t n, double vehicles) {
    std::fill(taken_.begin(), taken_.end(), 0.0);
    double left = vehicles;
    std::size_t young = 0;
    for (; young < cohorts_.size() && cohorts_[young].joined + old_after_ <= n && left > kNegligible; ++young) {
      left -= take_share(cohorts_[young], std::min(1.0, left / cohorts_[young].total));
    }
    while (young < cohorts_.size() && cohorts_[young].joined + old_after_ <= n) ++young;
    for (std::size_t j = 0; j < pmf_.size() && left > kNegligible; ++j) {
      double mass = 0.0;
      for (std::size_t c = young; c < cohorts_.size(); ++c) mass += cohorts_[c].by_need[j];
      if (mass <= 0.0) continue;
      const double share = std::min(1.0, left / mass);
      for (std::size_t c = young; c < cohorts_.size(); ++c) {
        const double t = cohorts_[c].by_need[j] * share;
        cohorts_[c].by_need[j] -= t;
        cohorts_[c].total -= t;
        taken_[j] += t;
      }
      left -= mass * share;
    }
    while (!cohorts_.empty() && cohorts_.front().total <= kNegligible) cohorts_.pop_front();
    return taken_;
  }

 private:
  struct Cohort {
    std::size_t joined = 0;
    std::vector<double> by_need;
    double total = 0.0;
  };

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
  std::size_t old_after_;
  std::deque<Cohort> cohorts_;
  std::vector<double> taken_;
};

}  // namespace yard::planner::fluid
