#pragma once
// The fluid of the policies that take their tasks in any order (isolated, orchestrated,
// orchestrated-metered): a vehicle done with a task, or just admitted, takes a bay of the
// nearest kind it still needs that has room, and waits in parking for the first of them to
// free otherwise; loading comes last. Private to yard::planner.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "fluid_parts.hpp"
#include "yard/core/yard.hpp"
#include "yard/planner/plan.hpp"

namespace yard::planner::fluid {

class FreeOrderYard {
 public:
  FreeOrderYard(const core::Yard& yard, const PlanRequest& request, std::size_t steps);

  /// Advances the fluid by one step; returns the vehicles that left the yard in it.
  double step(std::size_t n);

  double outside() const { return outside_; }
  double exited() const { return exited_; }
  double waiting_inside() const;
  double in_yard() const { return admitted_ - exited_ - failed_; }
  /// Adds each kind's bays taken, and the vehicles waiting that may take one of its bays.
  void add_occupancy(std::array<double, core::kStationKindCount>& busy,
                     std::array<double, core::kStationKindCount>& waiting) const;

  /// Vehicles are grouped by the kinds they have done of the three before loading: bit k for
  /// StationKind k. Done with all three, a vehicle wants loading.
  static constexpr std::size_t kClasses = 8;
  static constexpr std::size_t kDoneAll = kClasses - 1;

 private:
  /// Where a vehicle sets off from: a kind's stations, the entrance or parking.
  static constexpr std::size_t kFromEntrance = 4;
  static constexpr std::size_t kFromParking = 5;

  struct Kind {
    int capacity = 0;
    TaskTime time;
    double working = 0.0;
    double incoming = 0.0;                                ///< on the way to a bay counted for them
    std::vector<double> arrivals;                         ///< reaching a bay, by step
    std::vector<std::array<double, kClasses>> ends;       ///< tasks ending, by step and class after
    std::vector<std::array<double, kClasses>> ends_came;  ///< the same, times their arrival step
    double usable = 0.0;                                  ///< bays vehicles may take now (see share_bays)
    double inflow_per_minute = 0.0;                       ///< recent rate of vehicles sent to this kind
    double sent_now = 0.0;
    [[nodiscard]] double room() const { return std::max(0.0, usable - working - incoming); }
  };

  void finish_tasks(std::size_t n);
  void share_bays(std::size_t n);
  void move_parked(std::size_t n);
  void move_free(std::size_t n);
  void admit(std::size_t n);
  /// Sends up to `vehicles` of class `done`, come to the yard at step `came` on average, from
  /// `from` into the nearest kinds with room; returns how many it sent.
  double send(std::size_t n, std::size_t done, std::size_t from, double vehicles, double came);
  /// Counts bays of kind k for `vehicles` of class `done` and schedules their task ends.
  void start_drive(std::size_t n, std::size_t k, std::size_t done, std::size_t from, double vehicles, double came);
  double with_tasks_left(std::size_t n) const;
  /// Parks `vehicles` of class `done` that came at step `came` on average.
  void park(std::size_t done, double vehicles, double came);
  static void end_at(Kind& kind, std::size_t at, std::size_t done, double vehicles, double came);
  /// The kinds class `done` may take next, nearest to `from` first.
  const std::vector<std::size_t>& next_kinds(std::size_t done, std::size_t from) const {
    return next_kinds_[done][from];
  }

  bool metered_;
  double parking_;
  double rate_per_step_;
  std::size_t window_steps_;
  double failure_rate_;
  std::array<Kind, 4> kinds_{};
  std::array<std::array<int, 4>, 6> drive_{};  ///< steps from a place to a kind's nearest bay
  int steps_out_ = 1;
  std::array<std::array<std::vector<std::size_t>, 6>, kClasses> next_kinds_{};
  /// The parked vehicles that still need charging, in Eq. 1's order, and the needs of those
  /// elsewhere in the yard that still need it (vehicles by need bin). A vehicle keeps its need
  /// as it moves between the two; which of them moves is taken at random.
  std::optional<NeedQueue> charging_queue_;
  std::vector<double> unparked_needs_;
  double unparked_ = 0.0;
  /// Takes `vehicles` of the unparked needs at random; returns them by need bin.
  const std::vector<double>& take_unparked(double vehicles);
  std::vector<double> moved_;
  // Every group of vehicles carries the sum of their arrival steps (the *_came_ arrays):
  // Eq. 1's overtime term counts from arrival.
  std::array<std::array<double, 6>, kClasses> free_{};  ///< done this step, by class and place
  std::array<std::array<double, 6>, kClasses> free_came_{};
  std::array<double, kClasses> parked_{};  ///< waiting in parking, by class
  std::array<double, kClasses> parked_came_{};
  std::vector<double> exits_;
  double stay_minutes_ = 0.0;
  double stay_squared_cv_ = 0.0;
  double gate_inflow_ = 0.0;  ///< recent arrivals at the gate, per minute
  double outside_ = 0.0;
  double outside_came_ = 0.0;
  double admitted_ = 0.0;
  double exited_ = 0.0;
  double failed_ = 0.0;
};

}  // namespace yard::planner::fluid
