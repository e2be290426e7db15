// One full re-plan (priorities, assignment, prioritized Space-Time A* for every vehicle that
// needs a path) of the large yard at 340-vehicle demand, on real snapshots of a run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#include "recorded_run.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/core/adaptive.hpp"
#include "yard/core/station_rules.hpp"

namespace {

using namespace yard;

struct Recorded {
  core::Yard yard = config::load_yard_file(config::resolve_yard_path("large"));
  std::vector<core::Snapshot> snapshots;
  std::size_t busiest = 0;  // the tick whose full re-plan expands the most A* nodes
  std::size_t busiest_planned = 0;
  std::size_t busiest_expansions = 0;
  Recorded() {
    sim::WorldConfig c;
    c.demand = 340;
    c.seed = 1;
    c.policy = core::PolicyKind::orchestrated;
    snapshots = bench::record_snapshots(yard, c);
    for (auto& s : snapshots) s = bench::forcing_replan(std::move(s));
    core::OrchestratedConfig config;
    for (std::size_t i = 0; i < snapshots.size(); ++i) {
      const auto plan = core::plan_tick(yard, config, snapshots[i]);
      if (plan.expansions > busiest_expansions) {
        busiest_expansions = plan.expansions;
        busiest_planned = plan.planned;
        busiest = i;
      }
    }
  }
};

const Recorded& recorded() {
  static const Recorded r;
  return r;
}

/// Counters of the per-tick plan times in `micros`: how many, p50, p99 and the longest.
void report_percentiles(benchmark::State& state, std::vector<double> micros) {
  std::sort(micros.begin(), micros.end());
  auto at = [&](double q) { return micros[static_cast<std::size_t>(q * static_cast<double>(micros.size() - 1))]; };
  state.counters["ticks"] = static_cast<double>(micros.size());
  state.counters["p50_us"] = at(0.50);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = micros.back();
}

void BM_FullReplanBusiestTick(benchmark::State& state) {
  const auto& r = recorded();
  const core::OrchestratedConfig config;
  std::size_t expansions = 0;
  for (auto _ : state) {
    auto plan = core::plan_tick(r.yard, config, r.snapshots[r.busiest]);
    expansions = plan.expansions;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["vehicles_planned"] = static_cast<double>(r.busiest_planned);
  state.counters["vehicles_present"] = static_cast<double>(r.snapshots[r.busiest].vehicles.size());
  state.counters["astar_expansions"] = static_cast<double>(expansions);
  state.counters["tick"] = static_cast<double>(r.snapshots[r.busiest].tick);
}
BENCHMARK(BM_FullReplanBusiestTick)->Unit(benchmark::kMillisecond);

// Every tick of the run re-planned in full once per iteration; reports the distribution.
void BM_FullReplanEveryTick(benchmark::State& state) {
  const auto& r = recorded();
  const core::OrchestratedConfig config;
  std::vector<double> micros;
  for (auto _ : state) {
    micros.clear();
    for (const auto& s : r.snapshots) {
      const auto start = std::chrono::steady_clock::now();
      auto plan = core::plan_tick(r.yard, config, s);
      benchmark::DoNotOptimize(plan);
      micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    }
  }
  report_percentiles(state, micros);
}
BENCHMARK(BM_FullReplanEveryTick)->Unit(benchmark::kMillisecond)->Iterations(1);

/// `name` from the environment, or `otherwise`.
std::string from_environment(const char* name, const char* otherwise) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : otherwise;
}

/// The adaptive policy on the snapshots of its own run: every tick as the run planned it, and
/// the same ticks with one vehicle on the road blocked, which makes it re-plan every vehicle
/// on the road. The large yard at 340 unless YARD_BENCH_YARD (a preset or a yard file) and
/// YARD_BENCH_DEMAND say otherwise (tests/bench/scaling.sh).
struct RecordedAdaptive {
  core::Yard yard = config::load_yard_file(config::resolve_yard_path(from_environment("YARD_BENCH_YARD", "large")));
  std::vector<core::Snapshot> snapshots;
  RecordedAdaptive() {
    sim::WorldConfig c;
    c.demand = static_cast<std::uint32_t>(std::stoul(from_environment("YARD_BENCH_DEMAND", "340")));
    c.seed = 1;
    c.policy = core::PolicyKind::adaptive;
    snapshots = bench::record_snapshots(yard, c);
  }
};

/// Mean vehicles present per tick and mean broadcast path length of a vehicle on the road:
/// what the planner's work should grow with.
void report_work(benchmark::State& state, const std::vector<core::Snapshot>& snapshots) {
  double present = 0;
  double path_cells = 0;
  double on_road = 0;
  for (const auto& s : snapshots) {
    present += static_cast<double>(s.vehicles.size());
    for (const auto& v : s.vehicles) {
      if (!core::is_on_road(v)) continue;
      on_road += 1;
      path_cells += static_cast<double>(v.path.size());
    }
  }
  state.counters["vehicles_mean"] = present / static_cast<double>(std::max<std::size_t>(1, snapshots.size()));
  state.counters["path_mean"] = on_road > 0 ? path_cells / on_road : 0.0;
}

const RecordedAdaptive& recorded_adaptive() {
  static const RecordedAdaptive r;
  return r;
}

core::Snapshot blocking_one_on_the_road(core::Snapshot s) {
  for (auto& v : s.vehicles) {
    if (core::is_on_road(v)) {
      v.plan_blocked = true;
      break;
    }
  }
  return s;
}

void adaptive_every_tick(benchmark::State& state, bool blocked) {
  const auto& r = recorded_adaptive();
  const core::OrchestratedConfig config;
  std::vector<double> micros;
  for (auto _ : state) {
    micros.clear();
    for (const auto& recorded : r.snapshots) {
      const core::Snapshot s = blocked ? blocking_one_on_the_road(recorded) : recorded;
      const auto start = std::chrono::steady_clock::now();
      auto plan = core::plan_adaptive_tick(r.yard, config, s);
      benchmark::DoNotOptimize(plan);
      micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    }
  }
  report_percentiles(state, micros);
  report_work(state, r.snapshots);
}

void BM_AdaptiveEveryTick(benchmark::State& state) {
  adaptive_every_tick(state, false);
}
BENCHMARK(BM_AdaptiveEveryTick)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AdaptiveEveryTickRoadReplanned(benchmark::State& state) {
  adaptive_every_tick(state, true);
}
BENCHMARK(BM_AdaptiveEveryTickRoadReplanned)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
