#pragma once
// The adaptive policy's fluid: the yard's task order and the two streams that take the
// bottleneck early, each vehicle moving only into a bay counted for it. Private to
// yard::planner.

#include <array>
#include <cstddef>
#include <vector>

#include "fluid_parts.hpp"
#include "yard/core/yard.hpp"
#include "yard/planner/plan.hpp"

namespace yard::planner::fluid {

/// The adaptive policy's fluid: a vehicle moves (from outside, from parking or from its bay)
/// only into a bay counted for it, and holds its bay otherwise; beside the yard's order, two
/// streams take the bottleneck early (docs/sizing.md).
class HoldBayYard {
  using StationKind = core::StationKind;

  /// Where vehicles that take a free bay come from, in the order they get it.
  enum class Source {
    parking,   ///< waiting in parking: in the yard the longest, first in Eq. 1's order
    upstream,  ///< done in the previous kind's bays, or outside
  };

 public:
  HoldBayYard(const core::Yard& yard, const PlanRequest& request, std::size_t steps);

  /// Advances the fluid by one step; returns the vehicles that left the yard in it.
  double step(std::size_t n);
  void add_occupancy(std::array<double, core::kStationKindCount>& busy,
                     std::array<double, core::kStationKindCount>& waiting) const;
  double outside() const { return outside_; }
  double exited() const { return exited_; }
  double failed() const { return failed_; }
  double waiting_inside() const;
  double in_yard() const { return admitted_ - exited_ - failed_; }

 private:
  void finish_tasks(std::size_t n);
  void finish_tasks(std::size_t n, Stream& stream);
  void reach_pools(std::size_t n);
  void reach_pools(std::size_t n, Stream& stream);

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
  std::size_t queueing_delay_steps(const Pool& p, StationKind kind) const;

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
  std::size_t random_waits_steps(const Stream& stream) const;

  /// How long the fluid's own queue holds a vehicle, by Little's law: those outside beyond
  /// this step's arrivals and those in parking at the arrival rate, those done before loading
  /// and ready to move on at the rate into their next kind.
  double fluid_queue_minutes() const;

  /// Follows each kind's inflow, over every stream, over about its mean task time.
  void measure_inflow(std::size_t n);
  void start(Pool& p, std::size_t n, double vehicles);
  static void schedule_ends(Pool& p, std::size_t n, const std::vector<double>& by_need);
  static void schedule(std::vector<double>& events, std::size_t at, double vehicles);

  /// The next place is counted before anyone moves, downstream kinds first so
  /// that the bays they free are offered upstream in the same step. At the bottleneck the
  /// vehicles in their order go before the early ones (design.md, rule 2); at the other
  /// kinds, when the bottleneck is charging, the early ones go first: charged already, they
  /// top Eq. 1's battery term (at loading, where everyone is charged, the same order fits
  /// the simulation better than the other one). Vehicles waiting in parking go first, over
  /// every stream (in the yard the longest, they top Eq. 1's overtime term), then the vehicles
  /// done in the previous kind's bays (or outside, for a stream's first kind).
  void move_holding_bays(std::size_t n);

  /// Counts places of pool i of stream s for the vehicles from `source` and sends them on
  /// their way. A stream's entry pool takes from the yard's order: its first pool from
  /// outside (the arrivals that may take a bay, which the early stream shares), the later
  /// entry of the stream early after the first kind from the vehicles done at that kind. All
  /// but one of the bottleneck's bays may hold early vehicles; beyond that an early vehicle
  /// enters only while parking has a place to keep for it.
  void move_into(std::size_t n, std::size_t s, std::size_t i, Source source);

  /// Counts a bay of pool p for `moving` vehicles and schedules their arrival there.
  void send(std::size_t n, Pool& p, double moving);

  /// Rule 6: vehicles done in their bays that wait on each other in a circle of kinds (each
  /// for the kind the next one holds) change places at once, as many as the circle's
  /// thinnest wait.
  void move_circles(std::size_t n);

  /// Whether the vehicles of `stream` done in its pool i (one it uses) go to `to` next.
  static bool next_is(const Stream& stream, std::size_t i, StationKind to);
  /// Vehicles done in bays of `from` whose next kind is `to`, over every stream.
  double done_waiting(StationKind from, StationKind to) const;

  /// Moves `moving` of those vehicles into bays of `to`, from each stream in turn.
  void move_done(std::size_t n, StationKind from, StationKind to, double moving);

  /// The early streams' vehicles in (or counted for) the bottleneck's bays.
  double holders() const;

  /// How many early vehicles the bottleneck's bays hold without a parking place kept: all but one.
  double holders_without_place() const { return std::max(0.0, yard_capacity(bottleneck()) - 1.0); }

  /// Parking places kept for `early` vehicles in the bottleneck: those beyond holders_without_place().
  double kept_for(double early) const { return std::max(0.0, early - holders_without_place()); }

  StationKind bottleneck() const { return streams_[0].route.order[2]; }

  /// Free bottleneck bays that vehicles may take early: the policy counts those claims, and
  /// the parking places kept for them, before a done vehicle's move to parking (design.md,
  /// rule 2), so parking that a bottleneck bay freed goes to them first.
  double claimable_early() const;
  double yard_capacity(StationKind kind) const { return streams_[0].pools[streams_[0].index_of(kind)].capacity; }

  /// Bays of `kind` taken or counted, over every stream.
  double occupied(StationKind kind) const;

  /// Vehicles that want a bay of `kind` next: in parking or done before it, over every stream.
  double waiting_for(StationKind kind) const;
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

}  // namespace yard::planner::fluid
