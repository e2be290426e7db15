#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "yard/config/yard_generator.hpp"
#include "yard/planner/plan.hpp"

using namespace yard;

namespace {

planner::PlanForecast forecast(const core::Yard& yard, int demand, core::PolicyKind policy) {
  planner::PlanRequest request;
  request.demand = demand;
  request.policy = policy;
  return planner::plan(yard, request);
}

constexpr core::PolicyKind kPolicies[] = {core::PolicyKind::isolated, core::PolicyKind::orchestrated,
                                          core::PolicyKind::orchestrated_metered, core::PolicyKind::adaptive};

}  // namespace

TEST_CASE("planner: every vehicle that does not fail inspection leaves, within the bound", "[planner]") {
  const auto yard = test::preset("medium");
  for (auto policy : kPolicies) {
    for (int demand : {20, 160, 400}) {
      INFO(core::to_string(policy) << " at " << demand);
      const auto f = forecast(yard, demand, policy);
      CHECK(f.exited == Approx(demand * 0.995).epsilon(1e-4));
      CHECK(f.exited_in_window <= f.exited);
      CHECK(f.throughput_drain <= f.bound_per_hour);
      CHECK(f.throughput_window <= f.bound_per_hour);
      CHECK(f.last_exit_hours > 5.0);
      for (const auto& kind : f.kinds) {
        CHECK(kind.utilization >= 0.0);
        CHECK(kind.utilization <= 1.0 + 1e-9);
      }
    }
  }
}

TEST_CASE("planner: a light yard is its circuit time, an overloaded one its bound", "[planner]") {
  const auto yard = test::preset("large");
  const auto light = forecast(yard, 40, core::PolicyKind::adaptive);
  CHECK(light.load < 0.25);
  // Few vehicles wait: each leaves about a circuit (110 min of tasks) after it came.
  CHECK(light.throughput_window == Approx(8.0 * (300.0 - 115.0) / 300.0).epsilon(0.05));
  CHECK(light.kinds[0].peak_waiting < 1.0);
  const auto heavy = forecast(yard, 2000, core::PolicyKind::adaptive);
  CHECK(heavy.load > 5.0);
  CHECK(heavy.throughput_drain > 0.9 * heavy.bound_per_hour);
  CHECK(heavy.kinds[0].utilization > 0.9);
  CHECK(heavy.peak_outside > 1000.0);
}

TEST_CASE("planner: the gated policies carry no risk, orchestrated overloaded does", "[planner]") {
  const auto yard = test::preset("medium");
  CHECK(forecast(yard, 400, core::PolicyKind::adaptive).failure_risk == 0.0);
  CHECK(forecast(yard, 400, core::PolicyKind::orchestrated_metered).failure_risk == 0.0);
  CHECK(forecast(yard, 400, core::PolicyKind::orchestrated).failure_risk > 0.99);
  CHECK(forecast(yard, 80, core::PolicyKind::orchestrated).failure_risk < 0.01);
  const auto at_225 = forecast(yard, 225, core::PolicyKind::orchestrated).failure_risk;
  CHECK(at_225 > forecast(yard, 160, core::PolicyKind::orchestrated).failure_risk);
  CHECK(at_225 < forecast(yard, 300, core::PolicyKind::orchestrated).failure_risk);
}

TEST_CASE("planner: isolated is at risk where its laps can keep parking full, not where they cannot", "[planner]") {
  // Charging binds at 4 vehicles/h; 30 arrivals in the window overload it 1.5 times.
  config::GeneratorOptions small_parking;
  small_parking.seed = 3;
  small_parking.stations = {1, 1, 1, 1, 1};
  small_parking.capacity = {4, 6, 6, 4, 6};
  config::GeneratorOptions large_parking = small_parking;
  large_parking.capacity[4] = 40;  // more than one lane brings back over a dwell
  const auto cramped = config::generate_yard(small_parking, "cramped");
  const auto roomy = config::generate_yard(large_parking, "roomy");
  const auto at_risk = forecast(cramped, 30, core::PolicyKind::isolated);
  CHECK(at_risk.failure_risk > 0.5);
  CHECK(forecast(cramped, 10, core::PolicyKind::isolated).failure_risk < 0.05);
  const auto never = forecast(roomy, 30, core::PolicyKind::isolated);
  CHECK(never.failure_risk == 0.0);
  CHECK(never.failure_basis.rfind("none", 0) == 0);
  // Orchestrated strands whenever parking overflows, however large it is.
  CHECK(forecast(roomy, 200, core::PolicyKind::orchestrated).failure_risk > 0.5);
}

TEST_CASE("planner: the bottleneck is the kind with the lowest bound, not always charging", "[planner]") {
  config::GeneratorOptions options;
  options.seed = 4;
  options.stations = {2, 1, 1, 1, 1};
  options.capacity = {8, 4, 4, 2, 8};  // loading: 2 bays of 20 min = 6 vehicles/h
  const auto yard = config::generate_yard(options, "loading-bound");
  const auto f = forecast(yard, 120, core::PolicyKind::adaptive);
  CHECK(f.bottleneck == core::StationKind::loading);
  CHECK(f.bound_per_hour == Approx(6.0));
  CHECK(f.throughput_drain <= 6.0);
  CHECK(f.throughput_drain > 0.8 * 6.0);
  CHECK(f.kinds[static_cast<std::size_t>(core::StationKind::loading)].utilization >
        f.kinds[static_cast<std::size_t>(core::StationKind::charging)].utilization);
}

TEST_CASE("planner: the same request gives the same forecast", "[planner]") {
  const auto yard = test::preset("small");
  const auto a = forecast(yard, 100, core::PolicyKind::orchestrated);
  const auto b = forecast(yard, 100, core::PolicyKind::orchestrated);
  CHECK(a.throughput_window == b.throughput_window);
  CHECK(a.throughput_drain == b.throughput_drain);
  CHECK(a.failure_risk == b.failure_risk);
}

TEST_CASE("planner: bad requests are refused with the value named", "[planner]") {
  const auto yard = test::preset("small");
  planner::PlanRequest r;
  r.demand = -1;
  CHECK_THROWS_WITH(planner::plan(yard, r), Catch::Matchers::Contains("demand"));
  r.demand = 10;
  r.window_minutes = 0.0;
  CHECK_THROWS_WITH(planner::plan(yard, r), Catch::Matchers::Contains("window"));
  r.window_minutes = 300.0;
  r.inspection_failure_rate = 1.0;
  CHECK_THROWS_WITH(planner::plan(yard, r), Catch::Matchers::Contains("failure rate"));
  r.inspection_failure_rate = 0.0;
  CHECK(planner::plan(yard, r).exited == Approx(10.0));
  r.demand = 0;
  const auto empty = planner::plan(yard, r);
  CHECK(empty.exited == 0.0);
  CHECK(empty.throughput_drain == 0.0);
  CHECK(empty.failure_risk == 0.0);
}

TEST_CASE("planner: random arrivals wait for a bay below saturation, the fewer the bays the more", "[planner]") {
  // Charging binds at 85 % of its bound in both yards; the other kinds have room to spare.
  config::GeneratorOptions few;
  few.seed = 3;
  few.stations = {1, 1, 1, 1, 1};
  few.capacity = {3, 6, 6, 6, 16};
  config::GeneratorOptions many = few;
  many.stations = {3, 1, 1, 1, 1};
  many.capacity = {8, 12, 12, 12, 16};
  const auto charging = static_cast<std::size_t>(core::StationKind::charging);
  const auto at_few = forecast(config::generate_yard(few, "few"), 13, core::PolicyKind::isolated);
  const auto at_many = forecast(config::generate_yard(many, "many"), 102, core::PolicyKind::isolated);
  REQUIRE(at_few.load == Approx(0.867).epsilon(0.01));
  REQUIRE(at_many.load == Approx(0.85).epsilon(0.01));
  CHECK(at_few.kinds[charging].peak_waiting > 0.5);
  CHECK(at_few.kinds[charging].peak_waiting / 3.0 > at_many.kinds[charging].peak_waiting / 24.0);
}

TEST_CASE("planner: under adaptive, random arrivals wait at a kind before the bottleneck, the fewer its bays the more",
          "[planner]") {
  // Charging binds at 90 % of its bound in both yards; inspection has 2 bays (75 % busy) in
  // one and 8 in the other. The fluid itself queues at neither, so only the random waits tell
  // them apart. Simulated over seeds 1-30 (yardsim run ... --policy adaptive), the window is
  // 5.41 +/- 0.31 and 5.60 +/- 0.36 vehicles/h.
  config::GeneratorOptions two;
  two.seed = 3;
  two.stations = {1, 1, 1, 1, 1};
  two.capacity = {10, 2, 8, 8, 16};
  config::GeneratorOptions eight = two;
  eight.capacity = {10, 8, 8, 8, 16};
  const auto at_two = forecast(config::generate_yard(two, "two"), 45, core::PolicyKind::adaptive);
  const auto at_eight = forecast(config::generate_yard(eight, "eight"), 45, core::PolicyKind::adaptive);
  REQUIRE(at_two.bottleneck == core::StationKind::charging);
  REQUIRE(at_two.load == Approx(0.9).epsilon(0.01));
  REQUIRE(at_eight.load == Approx(0.9).epsilon(0.01));
  CHECK(at_two.throughput_window < at_eight.throughput_window - 0.05);
}

TEST_CASE("planner: the metered gate holds random arrivals outside before parking is full in the mean", "[planner]") {
  config::GeneratorOptions options;
  options.seed = 1;
  const auto yard = config::generate_yard(options, "generated-1");
  const auto metered = forecast(yard, 15, core::PolicyKind::orchestrated_metered);
  const auto open = forecast(yard, 15, core::PolicyKind::isolated);
  CHECK(open.peak_in_yard < yard.capacity_of(core::StationKind::parking));
  CHECK(metered.peak_outside > 0.5);
  CHECK(open.peak_outside == 0.0);
  CHECK(metered.throughput_window < 0.95 * open.throughput_window);
}

TEST_CASE("planner: under adaptive, vehicles waiting on each other in a circle of kinds change places", "[planner]") {
  // Two-way, 2 parking bays, bound 15/h by cleaning, at 1.5 times it. Vehicles that took
  // cleaning early wait in its bays for inspection, inspection's vehicles wait for charging
  // and charging's for cleaning; rule 6 moves such circles at once. Simulated over seeds
  // 1-30 (yardsim run ... --policy adaptive) the drain is 11.55 +/- 0.14 vehicles/h; a fluid
  // whose circles stand still forecasts 5.8.
  config::GeneratorOptions options;
  options.seed = 6012;
  options.one_way = false;
  options.capacity[static_cast<std::size_t>(core::StationKind::parking)] = 2;
  const auto f = forecast(config::generate_yard(options, "two-parking-bays"), 112, core::PolicyKind::adaptive);
  REQUIRE(f.bottleneck == core::StationKind::cleaning);
  REQUIRE(f.load == Approx(1.5).epsilon(0.01));
  CHECK(f.throughput_drain > 0.7 * f.bound_per_hour);
  CHECK(f.throughput_drain <= f.bound_per_hour);
}
