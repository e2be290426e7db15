#include "fluid_parts.hpp"

#include <algorithm>
#include <cmath>

namespace yard::planner::fluid {

using core::StationKind;

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

TaskTime task_time(StationKind kind) {
  const double mean = core::mean_service_minutes(kind);
  const double sd = kind == StationKind::charging ? 30.0 : 2.0;
  const double high = kind == StationKind::charging ? 120.0 : mean + 8.0 * sd;
  const double low_mass = normal_cdf((0.0 - mean) / sd);
  const double mass = normal_cdf((high - mean) / sd) - low_mass;
  TaskTime t;
  double m1 = 0.0;
  double m2 = 0.0;
  for (double from = 0.0; from < high; from += kStepMinutes) {
    const double to = std::min(high, from + kStepMinutes);
    const double p = (normal_cdf((to - mean) / sd) - normal_cdf((from - mean) / sd)) / mass;
    const double mid = 0.5 * (from + to);
    t.pmf.push_back(p);
    m1 += p * mid;
    m2 += p * mid * mid;
  }
  t.mean_minutes = m1;
  t.squared_cv = (m2 - m1 * m1) / (m1 * m1);
  return t;
}

}  // namespace yard::planner::fluid
