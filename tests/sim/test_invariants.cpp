#include <catch2/catch.hpp>

#include <array>
#include <span>
#include <sstream>

#include "../support/test_yards.hpp"
#include "../support/trace_checker.hpp"
#include "yard/sim/run.hpp"

using namespace yard;

namespace {

constexpr std::array kEveryPolicy{core::PolicyKind::isolated, core::PolicyKind::orchestrated,
                                  core::PolicyKind::orchestrated_metered, core::PolicyKind::adaptive};

void check_runs(const std::string& yard_name, std::uint32_t demand, std::uint64_t first_seed, std::uint64_t seeds,
                std::span<const core::PolicyKind> policies = kEveryPolicy) {
  const auto yard = test::preset(yard_name);
  for (auto policy : policies) {
    for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) {
      sim::RunOptions options;
      options.world.policy = policy;
      options.world.seed = seed;
      options.world.demand = demand;
      std::stringstream trace;
      options.trace = &trace;
      const auto summary = sim::run_in_process(yard, options);
      const auto report = test::check_trace(trace);
      INFO(yard_name << " " << demand << " " << core::to_string(policy) << " seed " << seed);
      for (const auto& v : report.violations) UNSCOPED_INFO(v);
      CHECK(report.violation_count == 0);
      CHECK(summary.collisions == 0);
      CHECK(summary.capacity_violations == 0);
      CHECK(summary.illegal_moves == 0);
      CHECK(report.exited == summary.exited);
      CHECK(report.result == sim::to_string(summary.result));
      CHECK(summary.arrivals > 0);
      if (summary.result == sim::RunResult::completed) {
        // Everybody who came either left with all four tasks done or failed inspection.
        CHECK(summary.exited + summary.failed_inspections == summary.arrivals);
      }
    }
  }
}

}  // namespace

TEST_CASE("invariants hold on the small yard, both policies", "[sim][invariants]") {
  // The paper's policies and metering here; adaptive has its own tests (tests/core/test_adaptive.cpp).
  check_runs("small", 80, 1, 3, std::span(kEveryPolicy).first(3));
}

TEST_CASE("invariants hold on every preset at every demand, many seeds", "[sim][invariants][slow]") {
  const auto paper = std::span(kEveryPolicy).first(3);
  check_runs("small", 60, 100, 4, paper);
  check_runs("small", 100, 100, 4, paper);
  check_runs("medium", 160, 100, 3, paper);
  check_runs("medium", 225, 100, 3, paper);
  check_runs("large", 225, 100, 2, paper);
  check_runs("large", 340, 100, 2, paper);
  // Adaptive at the light and middle demands; tests/core/test_adaptive.cpp takes it above the bound.
  const auto adaptive = std::span(kEveryPolicy).last(1);
  check_runs("small", 60, 100, 2, adaptive);
  check_runs("medium", 160, 100, 1, adaptive);
  check_runs("large", 225, 100, 1, adaptive);
}
