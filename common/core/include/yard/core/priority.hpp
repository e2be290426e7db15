#pragma once
/// Priority score of equation (1): p = 60 b + 20 c + 5 t + tau, in fixed point so that every
/// agent on every CPU orders vehicles identically.

#include <cstdint>

#include "yard/core/messages.hpp"

namespace yard::core {

/// Integer weights of equation (1); the paper's are the defaults.
struct PriorityWeights {
  std::int64_t battery = 60;    ///< per unit of b = 1 / max(charge hours left, 1/60)
  std::int64_t completed = 20;  ///< per station completed
  std::int64_t overtime = 5;    ///< per second in the yard beyond the mean circuit time
  std::int64_t trust = 1;       ///< per point of trust (0..10)
};

/// Mean service time of the circuit (Table I: 60 + 10 + 20 + 20 minutes), milliseconds.
inline constexpr std::int64_t kMeanServiceMilliseconds = 110LL * 60 * 1000;

/// Score of `vehicle` at tick `now` in millionths of a point. `circuit_travel_ticks` is the
/// driving part of the mean expected circuit time (Yard::expected_circuit_travel_ticks).
std::int64_t priority_micro(const VehicleState& vehicle, Tick now, Tick circuit_travel_ticks,
                            const PriorityWeights& weights);

/// Strict order: higher score first, lower id on equal scores.
inline bool higher_priority(std::int64_t score_a, VehicleId a, std::int64_t score_b, VehicleId b) {
  return score_a != score_b ? score_a > score_b : a < b;
}

}  // namespace yard::core
