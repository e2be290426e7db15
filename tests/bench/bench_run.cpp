// One five-hour run (with drain) per yard and policy, in process, at each yard's middle
// demand level of the paper.
#include <benchmark/benchmark.h>

#include "yard/config/yard_file.hpp"
#include "yard/sim/run.hpp"

namespace {

using namespace yard;

void BM_FiveHourRun(benchmark::State& state, const char* yard_name, std::uint32_t demand, core::PolicyKind policy) {
  const auto yard = config::load_yard_file(config::resolve_yard_path(yard_name));
  sim::RunOptions options;
  options.world.demand = demand;
  options.world.policy = policy;
  options.world.seed = 1;
  sim::RunSummary summary;
  for (auto _ : state) {
    summary = sim::run_in_process(yard, options);
    benchmark::DoNotOptimize(summary);
  }
  state.counters["ticks"] = static_cast<double>(summary.end_tick + 1);
  state.counters["arrivals"] = static_cast<double>(summary.arrivals);
  state.counters["replans"] = static_cast<double>(summary.replans);
}

BENCHMARK_CAPTURE(BM_FiveHourRun, small_isolated, "small", 80, core::PolicyKind::isolated)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FiveHourRun, small_orchestrated, "small", 80, core::PolicyKind::orchestrated)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FiveHourRun, medium_isolated, "medium", 160, core::PolicyKind::isolated)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FiveHourRun, medium_orchestrated, "medium", 160, core::PolicyKind::orchestrated)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FiveHourRun, large_isolated, "large", 225, core::PolicyKind::isolated)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FiveHourRun, large_orchestrated, "large", 225, core::PolicyKind::orchestrated)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
