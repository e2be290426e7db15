#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include "../support/test_yards.hpp"
#include "../support/trace_checker.hpp"
#include "yard/sim/run.hpp"
#include "yard/sim/world.hpp"

using namespace yard;
using Catch::Matchers::Contains;

TEST_CASE("an overloaded yard ends in facility failure, with tick and cause", "[sim][failure]") {
  const auto yard = test::preset("small");
  sim::RunOptions options;
  options.world.demand = 400;
  options.world.seed = 2;
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated}) {
    INFO(core::to_string(policy));
    options.world.policy = policy;
    std::stringstream trace;
    options.trace = &trace;
    const auto s = sim::run_in_process(yard, options);
    CHECK(s.result != sim::RunResult::completed);
    CHECK(s.failure_tick > 0);
    CHECK(s.failure_tick < core::kWindowTicks + options.world.drain_limit_ticks);
    CHECK_FALSE(s.cause.empty());
    CHECK(s.collisions == 0);
    const auto report = test::check_trace(trace);
    CHECK(report.violation_count == 0);
    CHECK(report.result == sim::to_string(s.result));
    CHECK(report.end_tick == s.end_tick);
  }
}

TEST_CASE("orchestrated strands a vehicle when every place is full", "[sim][failure]") {
  const auto yard = test::preset("small");
  sim::RunOptions options;
  options.world.demand = 400;
  options.world.seed = 2;
  options.world.policy = core::PolicyKind::orchestrated;
  const auto s = sim::run_in_process(yard, options);
  CHECK(s.result == sim::RunResult::facility_failure);
  CHECK_THAT(s.cause, Contains("stranded"));
}

TEST_CASE("a light load completes with every vehicle served", "[sim][outcome]") {
  const auto yard = test::preset("medium");
  sim::RunOptions options;
  options.world.demand = 30;
  options.world.seed = 4;
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated}) {
    options.world.policy = policy;
    const auto s = sim::run_in_process(yard, options);
    CHECK(s.result == sim::RunResult::completed);
    CHECK(s.exited + s.failed_inspections == s.arrivals);
    CHECK(s.throughput_window > 0.0);
    CHECK(s.throughput_drain > 0.0);
    // Never above the charging bottleneck: 28 bays / 1 h mean service.
    CHECK(s.throughput_drain <= 28.0);
    CHECK(s.mean_time_in_yard_s > 110 * 60 * 0.5);
    CHECK(s.distance_m > 0.0);
  }
}

TEST_CASE("without drain the run stops at the end of the window", "[sim][outcome]") {
  const auto yard = test::preset("small");
  sim::RunOptions options;
  options.world.demand = 60;
  options.world.seed = 4;
  options.world.drain = false;
  const auto s = sim::run_in_process(yard, options);
  CHECK(s.end_tick == core::kWindowTicks - 1);
  CHECK(s.exited == s.exited_in_window);
}

TEST_CASE("gate metering keeps an overloaded yard from failing", "[sim][outcome]") {
  const auto yard = test::preset("small");
  sim::RunOptions options;
  options.world.demand = 160;
  options.world.seed = 3;
  options.world.policy = core::PolicyKind::orchestrated;
  const auto plain = sim::run_in_process(yard, options);
  options.world.policy = core::PolicyKind::orchestrated_metered;
  std::stringstream trace;
  options.trace = &trace;
  const auto metered = sim::run_in_process(yard, options);
  CHECK(plain.result == sim::RunResult::facility_failure);
  CHECK(metered.result == sim::RunResult::completed);
  CHECK(metered.waited_outside > 0);
  CHECK(metered.exited + metered.failed_inspections == metered.arrivals);
  CHECK(test::check_trace(trace).violation_count == 0);
}

TEST_CASE("adaptive completes when more vehicles fail inspection than parking holds", "[sim][outcome]") {
  // The corridor yard has 2 parking and 2 inspection bays: a third failed vehicle waits in
  // its inspection bay for the rest of the run, and the yard goes on with the other one.
  const auto yard = test::corridor_yard();
  sim::RunOptions options;
  options.world.demand = 20;
  options.world.policy = core::PolicyKind::adaptive;
  options.world.inspection_failure_rate = 0.15;
  int overflowing = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.world.seed = seed;
    std::stringstream trace;
    options.trace = &trace;
    const auto s = sim::run_in_process(yard, options);
    if (s.failed_inspections != 3) continue;
    INFO("seed " << seed);
    ++overflowing;
    CHECK(s.result == sim::RunResult::completed);
    CHECK(s.exited + s.failed_inspections == s.arrivals);
    CHECK(test::check_trace(trace).violation_count == 0);
  }
  CHECK(overflowing > 0);
}

TEST_CASE("policy names round-trip", "[sim][outcome]") {
  for (auto p : {core::PolicyKind::isolated, core::PolicyKind::orchestrated, core::PolicyKind::orchestrated_metered}) {
    CHECK(core::policy_from_string(core::to_string(p)) == p);
  }
  CHECK_FALSE(core::policy_from_string("central"));
}

TEST_CASE("the task time choices change what the world draws, and bad ones are refused", "[sim][outcome]") {
  sim::WorldConfig config;
  config.demand = 200;
  config.seed = 3;
  const auto table_one = sim::arrival_schedule(config);
  config.task_times.charge_max_minutes = 90.0;
  const auto shorter = sim::arrival_schedule(config);
  REQUIRE(shorter.size() == table_one.size());
  core::Tick longest = 0;
  for (const auto& a : shorter) longest = std::max(longest, a.charge_need);
  CHECK(longest <= core::ticks_from_seconds(90.0 * 60.0));
  core::Tick longest_table_one = 0;
  for (const auto& a : table_one) longest_table_one = std::max(longest_table_one, a.charge_need);
  CHECK(longest_table_one > core::ticks_from_seconds(90.0 * 60.0));
  CHECK(sim::service_time(core::StationKind::parking, {120.0, 5.0}).mean_minutes == 5.0);
  CHECK(sim::service_time(core::StationKind::parking).mean_minutes == 2.0);
  config.task_times.charge_max_minutes = 0.5;
  CHECK_THROWS_WITH(sim::arrival_schedule(config), Contains("charge maximum"));
  config.task_times = {120.0, -1.0};
  CHECK_THROWS_WITH(sim::arrival_schedule(config), Contains("parking dwell"));
}
