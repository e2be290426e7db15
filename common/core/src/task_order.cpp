#include "yard/core/adaptive.hpp"

#include <algorithm>

namespace yard::core {

std::array<StationKind, 4> adaptive_task_order(const Yard& yard) {
  std::array<StationKind, 3> first{StationKind::charging, StationKind::inspection, StationKind::cleaning};
  // The loosest kinds come first: the vehicles waiting for the tightest one then wait in the
  // bays before it and in parking, close to it, and after it only loading is left, so the
  // yard empties soon after its last bottleneck task. Rates are compared by cross-multiplied
  // integers, so that no rounding can order two kinds differently on two machines.
  auto looser = [&](StationKind a, StationKind b) {
    const auto minutes = [](StationKind k) { return static_cast<long>(mean_service_minutes(k)); };
    const long rate_a = yard.capacity_of(a) * minutes(b);
    const long rate_b = yard.capacity_of(b) * minutes(a);
    return rate_a > rate_b || (rate_a == rate_b && a < b);
  };
  std::sort(first.begin(), first.end(), looser);
  return {first[0], first[1], first[2], StationKind::loading};
}

std::optional<StationKind> next_task_kind(const std::array<StationKind, 4>& order, TaskMask remaining) {
  for (StationKind kind : order) {
    if ((remaining & task_bit(kind)) != 0) return kind;
  }
  return std::nullopt;
}

}  // namespace yard::core
