#include "place_ledger.hpp"

#include <algorithm>

#include "yard/core/assignment.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {

PlaceLedger::PlaceLedger(const Yard& yard, StationKind bottleneck, TaskMask before_bottleneck)
    : yard_(yard),
      bottleneck_(bottleneck),
      before_bottleneck_(before_bottleneck),
      holders_without_place_(static_cast<std::uint32_t>(std::max(yard.capacity_of(bottleneck) - 1, 0))),
      used_(yard.stations().size(), 0) {}

bool PlaceLedger::holds_fallback(const VehicleState& v, bool heading) const {
  if ((v.remaining & before_bottleneck_) == 0) return false;
  StationId at = kNoStation;
  if (is_inside(v)) at = v.station;
  if (heading) at = v.assignment;
  return at < yard_.stations().size() && yard_.station(at).kind == bottleneck_;
}

std::uint32_t PlaceLedger::free_parking() const {
  std::uint32_t free = 0;
  for (std::size_t i = 0; i < used_.size(); ++i) {
    const Station& station = yard_.stations()[i];
    if (station.kind == StationKind::parking && station.capacity > used_[i]) {
      free += static_cast<std::uint32_t>(station.capacity - used_[i]);
    }
  }
  return free;
}

StationId PlaceLedger::parking_place(const VehicleState& v, int from) const {
  const bool may_take_kept = holds_fallback(v, false) || v.failed_inspection;
  if (free_parking() <= (may_take_kept ? 0U : fallbacks())) return kNoStation;
  return nearest_with_room(from, StationKind::parking);
}

StationId PlaceLedger::nearest_with_room(int from, StationKind kind) const {
  return nearest_station_with_room(yard_, from, {kind}, used_);
}

void PlaceLedger::count_claim(const VehicleState& v, StationId place) {
  if (place >= used_.size()) return;
  ++used_[place];
  if (yard_.station(place).kind == StationKind::parking && holds_fallback(v, false)) --holders_;
}

void PlaceLedger::release_claim(const VehicleState& v, bool early, StationId place) {
  if (place >= used_.size()) return;
  --used_[place];
  if (early) {
    --holders_;
  } else if (yard_.station(place).kind == StationKind::parking && holds_fallback(v, false)) {
    ++holders_;
  }
}

}  // namespace yard::core
