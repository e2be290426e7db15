#pragma once
/// The adaptive policy's count of places for one tick (docs/design.md, rules 2 and 3): the
/// bays and parking places taken or counted, by station, and the parking places kept for the
/// vehicles that took the bottleneck ahead of their order. One per planned tick; not
/// thread-safe.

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
  /// bottleneck early: a parking place stays kept for it until it is out of that bay, so
  /// that it never waits there for an earlier kind.
  [[nodiscard]] bool holds_fallback(const VehicleState& v, bool heading) const;

  /// Parking bays neither occupied nor counted for anyone (kept fallbacks not subtracted).
  [[nodiscard]] std::uint32_t free_parking() const;
  /// Parking places kept for early bottleneck vehicles.
  [[nodiscard]] std::uint32_t fallbacks() const { return fallbacks_; }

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
  /// Counts a bottleneck bay taken early at `id` and the parking place kept for its vehicle.
  void take_early(StationId id) {
    ++used_[id];
    ++fallbacks_;
  }
  /// Counts a fallback kept for a vehicle already in or heading for a bottleneck bay.
  void keep_fallback() { ++fallbacks_; }
  /// Counts `place` for `v`; a holder of a fallback that takes a parking place uses it up.
  void count_claim(const VehicleState& v, StationId place);
  /// Gives back what count_claim, or take_early when `early`, counted for `v`.
  void release_claim(const VehicleState& v, bool early, StationId place);

 private:
  const Yard& yard_;
  StationKind bottleneck_;
  TaskMask before_bottleneck_;
  std::vector<int> used_;
  std::uint32_t fallbacks_ = 0;
};

}  // namespace yard::core
