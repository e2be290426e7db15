#pragma once
/// The adaptive policy's count of places for one tick (docs/design.md, rules 2 and 3): the
/// bays and parking places taken or counted, by station, and the parking places kept for the
/// vehicles that took the bottleneck ahead of their order. All but one of the bottleneck's bays
/// may hold such vehicles without a place kept: the kept places are the holders beyond that
/// many, so one bay always stays with the task order. One per planned tick; not thread-safe.

#include <cstdint>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

class PlaceLedger {
 public:
  /// `bottleneck` is the task order's third kind, `before_bottleneck` the kinds before it.
  PlaceLedger(const Yard& yard, StationKind bottleneck, TaskMask before_bottleneck);

  /// A vehicle in (or heading for) a bottleneck bay with an earlier kind still to do took the
  /// bottleneck early: it is a holder until it is out of that bay, and parking keeps places
  /// for the holders beyond the bottleneck's bays less one (fallbacks()).
  [[nodiscard]] bool holds_fallback(const VehicleState& v, bool heading) const;

  /// Parking bays neither occupied nor counted for anyone (kept fallbacks not subtracted).
  [[nodiscard]] std::uint32_t free_parking() const;
  /// Parking places kept for early bottleneck vehicles: the holders beyond the bottleneck's
  /// bays less one.
  [[nodiscard]] std::uint32_t fallbacks() const { return kept_for(holders_); }
  /// Whether one more vehicle may take the bottleneck early: it needs no kept place, or a
  /// free parking place is left for it beyond those kept.
  [[nodiscard]] bool may_add_holder() const { return free_parking() >= kept_for(holders_ + 1); }

  /// The nearest parking place for `v` from cell `from`, or kNoStation. Kept places are left
  /// to their holders and to vehicles that failed inspection: those need parking for good,
  /// and one that waited for it would hold an inspection bay that holders may be waiting for.
  [[nodiscard]] StationId parking_place(const VehicleState& v, int from) const;
  /// The nearest station of `kind` with room from cell `from`, or kNoStation.
  [[nodiscard]] StationId nearest_with_room(int from, StationKind kind) const;
  /// Places taken or counted at station `id`.
  [[nodiscard]] int used_at(StationId id) const { return used_[id]; }

  /// Counts a place at `id` with no fallback changed (a bay occupied, headed for, or handed over).
  void take(StationId id) { ++used_[id]; }
  /// Counts a bottleneck bay taken early at `id` and its vehicle as a holder.
  void take_early(StationId id) {
    ++used_[id];
    ++holders_;
  }
  /// Counts a holder already in or heading for a bottleneck bay.
  void keep_fallback() { ++holders_; }
  /// Counts `place` for `v`; a holder of a fallback that takes a parking place uses it up.
  void count_claim(const VehicleState& v, StationId place);
  /// Gives back what count_claim, or take_early when `early`, counted for `v`.
  void release_claim(const VehicleState& v, bool early, StationId place);

 private:
  [[nodiscard]] std::uint32_t kept_for(std::uint32_t holders) const {
    return holders > holders_without_place_ ? holders - holders_without_place_ : 0;
  }

  const Yard& yard_;
  StationKind bottleneck_;
  TaskMask before_bottleneck_;
  std::uint32_t holders_without_place_;  ///< the bottleneck's bays less one
  std::vector<int> used_;
  std::uint32_t holders_ = 0;  ///< vehicles in or heading for a bottleneck bay ahead of their order
};

}  // namespace yard::core
