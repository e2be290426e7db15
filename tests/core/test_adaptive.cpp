#include <catch2/catch.hpp>

#include <array>
#include <initializer_list>
#include <sstream>
#include <string>

#include "../support/test_yards.hpp"
#include "../support/trace_checker.hpp"
#include "yard/config/yard_generator.hpp"
#include "yard/core/adaptive.hpp"
#include "yard/sim/run.hpp"

using namespace yard;

namespace {

/// The corridor yard with one parking bay instead of two (its exit a dead-end road cell
/// beside it): roads two-way everywhere and almost nowhere to wait.
core::Yard corridor_one_parking_bay() {
  std::string text = test::kCorridorYard;
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("#LL#PP#DD###", "#LL#P.#DD###");
  replace("kind: parking, symbol: P, capacity: 2, gate: [4, 4], exit: [5, 4]",
          "kind: parking, symbol: P, capacity: 1, gate: [4, 4], exit: [5, 5]");
  return config::load_yard_text(text, "corridor-one-parking.yaml");
}

/// Runs the adaptive policy and checks that it ends with every vehicle served: no failure,
/// no gridlock, no collision, a valid trace.
test::TraceReport check_completes(const core::Yard& yard, std::uint32_t demand, std::uint64_t seed,
                                  const core::OrchestratedConfig& parameters = {}, std::string* trace_text = nullptr) {
  sim::RunOptions options;
  options.world.policy = core::PolicyKind::adaptive;
  options.world.seed = seed;
  options.world.demand = demand;
  options.orchestrated = parameters;
  std::stringstream trace;
  options.trace = &trace;
  const auto s = sim::run_in_process(yard, options);
  if (trace_text != nullptr) *trace_text = trace.str();
  const auto report = test::check_trace(trace);
  INFO(yard.name() << " demand " << demand << " seed " << seed << ": " << sim::to_string(s.result) << " " << s.cause);
  for (const auto& v : report.violations) UNSCOPED_INFO(v);
  CHECK(s.result == sim::RunResult::completed);
  CHECK(report.violation_count == 0);
  CHECK(s.collisions == 0);
  CHECK(s.capacity_violations == 0);
  CHECK(s.illegal_moves == 0);
  CHECK(s.exited + s.failed_inspections == s.arrivals);
  return report;
}

}  // namespace

TEST_CASE("adaptive task order: loosest bound first, loading last", "[core][adaptive]") {
  // small: inspection 10 bays / 10 min = 60/h, cleaning 10 / 20 min = 30/h, charging 14 / 60 min.
  const auto order = core::adaptive_task_order(test::preset("small"));
  CHECK(order == std::array{core::StationKind::inspection, core::StationKind::cleaning, core::StationKind::charging,
                            core::StationKind::loading});
  // corridor: 2 bays of each, and a second charging station: cleaning and loading tie at
  // 6/h, inspection 12/h, charging 4/h.
  const auto corridor = core::adaptive_task_order(test::corridor_yard());
  CHECK(corridor == std::array{core::StationKind::inspection, core::StationKind::cleaning, core::StationKind::charging,
                               core::StationKind::loading});
  CHECK(core::next_task_kind(order, core::kAllTasks) == core::StationKind::inspection);
  CHECK(core::next_task_kind(order, core::task_bit(core::StationKind::loading)) == core::StationKind::loading);
  CHECK_FALSE(core::next_task_kind(order, 0).has_value());
}

TEST_CASE("adaptive serves every vehicle of an overloaded two-way yard", "[sim][adaptive]") {
  // The corridor's bound is charging's 4 vehicles/h: demand 40 in five hours is twice that.
  const auto corridor = test::corridor_yard();
  for (std::uint32_t demand : {10U, 40U}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) check_completes(corridor, demand, seed);
  }
  check_completes(corridor_one_parking_bay(), 30, 1);
}

TEST_CASE("adaptive's admission limits hold and every vehicle is still served", "[sim][adaptive][slow]") {
  const auto small = test::preset("small");
  std::string unlimited;
  const auto free_gate = check_completes(small, 140, 1, {}, &unlimited);
  core::OrchestratedConfig capped;
  capped.admission.max_in_yard = 12;
  REQUIRE(free_gate.peak_in_yard > capped.admission.max_in_yard);  // else the cap proves nothing
  std::string limited;
  CHECK(check_completes(small, 140, 1, capped, &limited).peak_in_yard <= 12);
  CHECK(limited != unlimited);
  core::OrchestratedConfig reserve;
  reserve.admission.parking_reserve = 8;
  std::string reserved;
  (void)check_completes(small, 140, 1, reserve, &reserved);
  CHECK(reserved != unlimited);
  core::OrchestratedConfig one_at_a_time;  // the tightest gate on the tightest yard
  one_at_a_time.admission.max_in_yard = 1;
  one_at_a_time.admission.parking_reserve = 1;
  CHECK(check_completes(corridor_one_parking_bay(), 10, 2, one_at_a_time).peak_in_yard == 1);
}

TEST_CASE("adaptive serves every vehicle of the presets above their bound", "[sim][adaptive]") {
  check_completes(test::preset("small"), 140, 1);  // 28 arrivals/h against a bound of 14
}

/// Every demand and seed of `yards` at each demand of `demands`.
template <typename Yards>
void check_all(const Yards& yards, std::initializer_list<std::uint32_t> demands, std::uint64_t first_seed,
               std::uint64_t seeds) {
  for (const core::Yard& yard : yards) {
    for (std::uint32_t demand : demands) {
      for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) check_completes(yard, demand, seed);
    }
  }
}

TEST_CASE("adaptive never fails: two-way yards with little parking, presets far above their bound",
          "[sim][adaptive][slow]") {
  check_all(std::array{test::corridor_yard(), corridor_one_parking_bay()}, {20U, 60U}, 10, 4);
  check_completes(test::preset("small"), 250, 10);
  check_completes(test::preset("medium"), 225, 10);
}

TEST_CASE("adaptive never fails, many seeds", "[sim][adaptive][full]") {
  check_all(std::array{test::corridor_yard(), corridor_one_parking_bay()}, {5U, 20U, 60U}, 100, 20);
  check_all(std::array{test::preset("small")}, {100U, 250U}, 100, 4);
  check_all(std::array{test::preset("medium")}, {225U}, 100, 4);
  check_all(std::array{test::preset("large")}, {340U}, 100, 4);
}

namespace {

/// Generated yards of seeds 1..count, one-way and two-way alike, each at 1.5 times what its
/// bottleneck serves in the window (overloaded) and at its bound, over `seeds` seeds.
/// `parking_bays` sets the bays of the parking station (0: drawn).
void check_generated(std::uint64_t count, std::uint64_t seeds, int parking_bays = 0) {
  for (std::uint64_t g = 1; g <= count; ++g) {
    for (bool one_way : {true, false}) {
      config::GeneratorOptions generator;
      generator.seed = g;
      generator.one_way = one_way;
      generator.capacity[static_cast<std::size_t>(core::StationKind::parking)] = parking_bays;
      const auto yard = config::generate_yard(generator, "generated-" + std::to_string(g));
      const double window_hours = core::seconds_from_ticks(core::kWindowTicks) / 3600.0;
      const double bound = core::bound_per_hour(yard, core::bottleneck_kind(yard)) * window_hours;
      for (double share : {1.0, 1.5}) {
        const auto demand = static_cast<std::uint32_t>(std::max(1.0, share * bound));
        for (std::uint64_t seed = 1; seed <= seeds; ++seed) check_completes(yard, demand, seed);
      }
    }
  }
}

}  // namespace

TEST_CASE("adaptive never fails on generated yards, one-way and two-way, at and above their bound",
          "[sim][adaptive][slow]") {
  check_generated(4, 2);
  check_generated(4, 2, 2);
}

TEST_CASE("adaptive never fails on many generated yards", "[sim][adaptive][full]") {
  check_generated(50, 4);
  check_generated(30, 4, 2);
}

TEST_CASE("adaptive: vehicles that fail inspection find parking while charging is full of early vehicles",
          "[sim][adaptive]") {
  // Generated yards 38 and 48 at demand 90, seed 29: three vehicles fail inspection while
  // vehicles that took charging early hold 9 to 13 of the charging bays (generated-48: all 12
  // at the first failure, with a parking place kept for the twelfth).
  for (std::uint64_t g : {38U, 48U}) {
    config::GeneratorOptions generator;
    generator.seed = g;
    check_completes(config::generate_yard(generator, "generated-" + std::to_string(g)), 90, 29);
  }
}

TEST_CASE("adaptive: a circle of waits moves only when each place frees two ticks before its follower is in",
          "[sim][adaptive]") {
  // Generated yard 7056, two-way, one parking station of 2 bays, at demand 85, seed 88002:
  // vehicles that took charging early wait there for inspection while vehicles done at
  // inspection wait for charging. A circle whose follower is planned inside the tick after
  // its leaver is on the road leaves that follower at the gate (the station admits a tick
  // later), and the road re-planned around it ends nose to nose by cleaning's gate.
  config::GeneratorOptions generator;
  generator.seed = 7056;
  generator.one_way = false;
  generator.stations[static_cast<std::size_t>(core::StationKind::parking)] = 1;
  generator.capacity[static_cast<std::size_t>(core::StationKind::parking)] = 2;
  check_completes(config::generate_yard(generator, "generated-7056"), 85, 88002);
}

TEST_CASE("adaptive: a circle of waits through vehicles that failed inspection moves at once", "[sim][adaptive]") {
  // Generated yard 2, two-way, 2 parking bays, at demand 89, seed 4: two vehicles fail
  // inspection and wait in both inspection bays for parking, while both parking bays hold
  // vehicles that made way from charging and wait for inspection.
  config::GeneratorOptions generator;
  generator.seed = 2;
  generator.one_way = false;
  generator.capacity[static_cast<std::size_t>(core::StationKind::parking)] = 2;
  check_completes(config::generate_yard(generator, "generated-2"), 89, 4);
}
