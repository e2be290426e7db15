#pragma once
/// Units of the yard model. Inside the core every duration is an integer number of ticks;
/// the API converts to and from seconds at the edges only, so no floating-point noise can
/// decide an outcome.

#include <cmath>
#include <cstdint>

namespace yard::core {

/// A simulation step: the time a vehicle needs to drive one 10 m cell at 16.1 km/h.
using Tick = std::int32_t;

/// Milliseconds in one tick: 10 m / 4.4722 m/s = 2.236 s.
inline constexpr std::int64_t kTickMilliseconds = 2236;
inline constexpr double kTickSeconds = 2.236;
inline constexpr double kCellMeters = 10.0;

/// Ticks in the paper's five-hour peak window (18,000 s / 2.236 s, rounded down).
inline constexpr Tick kWindowTicks = static_cast<Tick>(18'000'000 / kTickMilliseconds);

/// Rounds a duration in seconds to the nearest whole tick (half away from zero).
inline Tick ticks_from_seconds(double seconds) {
  return static_cast<Tick>(std::llround(seconds * 1000.0 / static_cast<double>(kTickMilliseconds)));
}

inline double seconds_from_ticks(std::int64_t ticks) {
  return static_cast<double>(ticks * kTickMilliseconds) / 1000.0;
}

}  // namespace yard::core
