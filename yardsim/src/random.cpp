#include "yard/sim/random.hpp"

#include <cmath>
#include <stdexcept>

namespace yard::sim {
namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

Random::Random(std::uint64_t seed, Stream stream, std::uint64_t index, std::uint64_t sub_index)
    : engine_(splitmix(splitmix(splitmix(seed) ^ static_cast<std::uint64_t>(stream)) ^ index) ^
              (sub_index * 0x632be59bd9b4e019ULL)) {}

double Random::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

std::uint64_t Random::uniform_int(std::uint64_t low, std::uint64_t high) {
  if (low > high) throw std::invalid_argument("[yard::sim::Random::uniform_int] empty range");
  const std::uint64_t span = high - low;
  if (span == ~std::uint64_t{0}) return engine_();
  const std::uint64_t range = span + 1;
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return low + x % range;
}

double Random::normal(double mean, double sd) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + sd * spare_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * factor;
  has_spare_ = true;
  return mean + sd * u * factor;
}

double Random::truncated_normal(double mean, double sd, double low, double high) {
  for (int attempt = 0; attempt < 10'000; ++attempt) {
    const double x = normal(mean, sd);
    if (x >= low && x <= high) return x;
  }
  throw std::runtime_error("[yard::sim::Random::truncated_normal] interval holds almost no mass");
}

double Random::exponential(double mean) {
  return -mean * std::log(1.0 - uniform());
}

}  // namespace yard::sim
