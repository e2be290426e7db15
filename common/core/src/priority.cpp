#include "yard/core/priority.hpp"

#include <algorithm>

namespace yard::core {

std::int64_t priority_micro(const VehicleState& v, Tick now, Tick circuit_travel_ticks, const PriorityWeights& w) {
  // b = 1 / max(h, 1/60) with h = remaining_ms / 3.6e6, so b in micro-units is
  // 3.6e12 / max(remaining_ms, 60'000).
  const std::int64_t remaining_ms = std::max<std::int64_t>(v.charge_remaining, 0) * kTickMilliseconds;
  const std::int64_t battery = w.battery * 3'600'000'000'000LL / std::max<std::int64_t>(remaining_ms, 60'000);
  const std::int64_t completed = w.completed * 1'000'000LL * v.completed;
  const std::int64_t elapsed_ms = static_cast<std::int64_t>(now - v.entry_tick) * kTickMilliseconds;
  const std::int64_t expected_ms =
      static_cast<std::int64_t>(circuit_travel_ticks) * kTickMilliseconds + kMeanServiceMilliseconds;
  const std::int64_t overtime = w.overtime * std::max<std::int64_t>(elapsed_ms - expected_ms, 0) * 1000;
  const std::int64_t trust = w.trust * v.trust_micro;
  return battery + completed + overtime + trust;
}

}  // namespace yard::core
