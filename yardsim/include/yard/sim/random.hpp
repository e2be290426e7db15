#pragma once
/// Seeded random streams. Every draw of a run comes from a stream derived from the run's
/// seed and a purpose (and vehicle), so that both policies see the same arrivals and the
/// same service times for the same seed, and a result names its seed. Only the world
/// draws; agents never do. std::mt19937_64's output is fixed by the C++ standard; the
/// distributions are written here because the standard library's are not portable.

#include <cstdint>
#include <random>

namespace yard::sim {

enum class Stream : std::uint64_t {
  arrivals = 1,
  vehicle_attributes = 2,
  service = 3,
  inspection_failure = 4,
};

class Random {
 public:
  Random(std::uint64_t seed, Stream stream, std::uint64_t index = 0, std::uint64_t sub_index = 0);
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform integer in [low, high], without modulo bias.
  std::uint64_t uniform_int(std::uint64_t low, std::uint64_t high);
  /// Normal(mean, sd) by Marsaglia's polar method.
  double normal(double mean, double sd);
  /// Normal(mean, sd) conditioned on [low, high] (redrawn until inside; bounded tries).
  double truncated_normal(double mean, double sd, double low, double high);
  /// Exponential with the given mean.
  double exponential(double mean);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace yard::sim
