#include "yard/planner/size.hpp"

#include <algorithm>
#include <limits>

namespace yard::planner {
namespace {

using core::StationKind;

constexpr StationKind kKinds[] = {StationKind::charging, StationKind::inspection, StationKind::cleaning,
                                  StationKind::loading, StationKind::parking};

int bays_of(const core::YardSpec& spec, char symbol) {
  int n = 0;
  for (const auto& row : spec.map) n += static_cast<int>(std::count(row.begin(), row.end(), symbol));
  return n;
}

/// The first blocked cell, row-major, beside a bay with `symbol`.
std::optional<core::Cell> free_cell_beside(const core::YardSpec& spec, char symbol) {
  const int height = static_cast<int>(spec.map.size());
  auto is = [&](int x, int y, char c) {
    return y >= 0 && y < height && x >= 0 && x < static_cast<int>(spec.map[static_cast<std::size_t>(y)].size()) &&
           spec.map[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] == c;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < static_cast<int>(spec.map[static_cast<std::size_t>(y)].size()); ++x) {
      if (!is(x, y, '#')) continue;
      if (is(x - 1, y, symbol) || is(x + 1, y, symbol) || is(x, y - 1, symbol) || is(x, y + 1, symbol)) {
        return core::Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)};
      }
    }
  }
  return std::nullopt;
}

/// `base` with `added` bays of each kind, or nullopt when the map has no room for them.
std::optional<core::YardSpec> with_added(const core::YardSpec& base,
                                         const std::array<int, core::kStationKindCount>& added) {
  core::YardSpec spec = base;
  for (StationKind kind : kKinds) {
    for (int i = 0; i < added[static_cast<std::size_t>(kind)]; ++i) {
      if (!add_bay(spec, kind)) return std::nullopt;
    }
  }
  return spec;
}

/// The forecast on `base` with `added` bays, or nullopt when the map has no room for them.
std::optional<PlanForecast> forecast_with(const core::YardSpec& base,
                                          const std::array<int, core::kStationKindCount>& added,
                                          const PlanRequest& request) {
  const auto spec = with_added(base, added);
  if (!spec) return std::nullopt;
  return plan(core::Yard::build(*spec), request);
}

int total(const std::array<int, core::kStationKindCount>& added) {
  int n = 0;
  for (int a : added) n += a;
  return n;
}

/// Drops added bays, one kind at a time, while the target is still met.
void prune(const core::YardSpec& base, const PlanRequest& request, const SizeTarget& target,
           std::array<int, core::kStationKindCount>& added) {
  bool dropped = true;
  while (dropped) {
    dropped = false;
    for (StationKind kind : kKinds) {
      auto fewer = added;
      if (fewer[static_cast<std::size_t>(kind)] == 0) continue;
      --fewer[static_cast<std::size_t>(kind)];
      const auto f = forecast_with(base, fewer, request);
      if (f && shortfall(*f, target) <= 0.0) {
        added = fewer;
        dropped = true;
      }
    }
  }
}

struct Step {
  std::array<int, core::kStationKindCount> added{};
  PlanForecast forecast;
};

/// The addition of one bay (or, with `pairs`, of two bays of different kinds) that lowers the
/// shortfall below `miss` the most; ties go to the lower kinds.
std::optional<Step> best_step(const core::YardSpec& base, const PlanRequest& request, const SizeTarget& target,
                              const std::array<int, core::kStationKindCount>& added, double miss, bool pairs) {
  std::optional<Step> best;
  for (std::size_t a = 0; a < std::size(kKinds); ++a) {
    for (std::size_t b = pairs ? a + 1 : a; b < (pairs ? std::size(kKinds) : a + 1); ++b) {
      auto more = added;
      ++more[static_cast<std::size_t>(kKinds[a])];
      if (pairs) ++more[static_cast<std::size_t>(kKinds[b])];
      const auto f = forecast_with(base, more, request);
      if (f && shortfall(*f, target) < miss - 1e-12) {
        miss = shortfall(*f, target);
        best = Step{more, *f};
      }
    }
  }
  return best;
}

}  // namespace

double shortfall(const PlanForecast& f, const SizeTarget& t) {
  double miss = 0.0;
  if (t.throughput_window && *t.throughput_window > 0.0) {
    miss += std::max(0.0, (*t.throughput_window - f.throughput_window) / *t.throughput_window);
  }
  if (t.throughput_drain && *t.throughput_drain > 0.0) {
    miss += std::max(0.0, (*t.throughput_drain - f.throughput_drain) / *t.throughput_drain);
  }
  return miss + std::max(0.0, f.failure_risk - t.max_failure_rate);
}

std::optional<std::string> add_bay(core::YardSpec& spec, StationKind kind) {
  core::StationSpec* best = nullptr;
  std::optional<core::Cell> best_cell;
  for (auto& s : spec.stations) {
    if (s.kind != kind) continue;
    const auto cell = free_cell_beside(spec, s.symbol);
    if (!cell) continue;
    if (best == nullptr || bays_of(spec, s.symbol) < bays_of(spec, best->symbol)) {
      best = &s;
      best_cell = cell;
    }
  }
  if (best == nullptr) return std::nullopt;
  spec.map[static_cast<std::size_t>(best_cell->y)][static_cast<std::size_t>(best_cell->x)] = best->symbol;
  ++best->capacity;
  return best->name;
}

SizeResult size_yard(const core::YardSpec& base, const PlanRequest& request, const SizeTarget& target,
                     int max_added_bays) {
  std::array<int, core::kStationKindCount> added{};
  PlanForecast current = plan(core::Yard::build(base), request);
  bool stalled = false;
  while (shortfall(current, target) > 0.0 && total(added) < max_added_bays) {
    // One bay of a kind, or, when two kinds bind together and neither helps alone, one of each.
    auto step = best_step(base, request, target, added, shortfall(current, target), false);
    if (!step && total(added) + 2 <= max_added_bays) {
      step = best_step(base, request, target, added, shortfall(current, target), true);
    }
    if (!step) {
      stalled = true;
      break;
    }
    added = step->added;
    current = step->forecast;
  }
  SizeResult result;
  result.met = shortfall(current, target) <= 0.0;
  result.stalled = stalled;
  if (result.met) prune(base, request, target, added);
  result.added = added;
  result.spec = *with_added(base, added);  // every count kept was placed during the search
  result.forecast = plan(core::Yard::build(result.spec), request);
  return result;
}

}  // namespace yard::planner
