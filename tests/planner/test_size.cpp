#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/planner/size.hpp"

using namespace yard;

namespace {

planner::PlanRequest request_of(int demand, core::PolicyKind policy) {
  planner::PlanRequest r;
  r.demand = demand;
  r.policy = policy;
  return r;
}

}  // namespace

TEST_CASE("a yard written as text loads as the same yard", "[planner][config]") {
  for (const char* name : {"small", "medium", "large"}) {
    INFO(name);
    const auto yard = test::preset(name);
    const auto again = config::load_yard_text(config::yard_text(config::yard_spec(yard)), "again.yaml");
    CHECK(again.hash() == yard.hash());
  }
}

TEST_CASE("an added bay raises one station's capacity and leaves the roads alone", "[planner]") {
  const auto yard = test::preset("small");
  auto spec = config::yard_spec(yard);
  const auto station = planner::add_bay(spec, core::StationKind::charging);
  REQUIRE(station);
  const auto bigger = core::Yard::build(spec);
  CHECK(bigger.capacity_of(core::StationKind::charging) == yard.capacity_of(core::StationKind::charging) + 1);
  CHECK(bigger.capacity_of(core::StationKind::parking) == yard.capacity_of(core::StationKind::parking));
  CHECK(bigger.expected_circuit_travel_ticks() == yard.expected_circuit_travel_ticks());
  for (int c = 0; c < yard.cell_count(); ++c) CHECK(bigger.drivable(yard.cell(c)) == yard.drivable(yard.cell(c)));
  // Bays go to the smaller station of the kind first.
  const auto& grown = bigger.station(bigger.station_id(*station));
  for (auto id : bigger.stations_of(core::StationKind::charging)) CHECK(bigger.station(id).capacity <= grown.capacity);
}

TEST_CASE("a station takes bays until no blocked cell is left beside it", "[planner]") {
  // Bays fill the blocked cells beside a station until none is left; the yard stays valid.
  auto full = config::yard_spec(test::preset("small"));
  int added = 0;
  while (planner::add_bay(full, core::StationKind::inspection) && added < 1000) ++added;
  CHECK(added > 0);
  CHECK(added < 1000);
  CHECK_FALSE(planner::add_bay(full, core::StationKind::inspection));
  CHECK_NOTHROW(core::Yard::build(full));
}

TEST_CASE("sizing adds the bottleneck's bays, and no more than the target needs", "[planner]") {
  const auto base = config::yard_spec(test::preset("small"));
  const auto request = request_of(100, core::PolicyKind::adaptive);
  const double today = planner::plan(test::preset("small"), request).throughput_window;
  planner::SizeTarget target;
  target.throughput_window = today + 0.5;
  const auto r = planner::size_yard(base, request, target, 40);
  REQUIRE(r.met);
  CHECK(r.forecast.throughput_window >= today + 0.5);
  CHECK(r.added[static_cast<std::size_t>(core::StationKind::charging)] > 0);
  // One bay fewer of any added kind misses the target.
  for (int k = 0; k < core::kStationKindCount; ++k) {
    if (r.added[static_cast<std::size_t>(k)] == 0) continue;
    auto fewer = r.added;
    --fewer[static_cast<std::size_t>(k)];
    auto spec = base;
    for (int kind = 0; kind < core::kStationKindCount; ++kind) {
      for (int i = 0; i < fewer[static_cast<std::size_t>(kind)]; ++i) {
        REQUIRE(planner::add_bay(spec, static_cast<core::StationKind>(kind)));
      }
    }
    CHECK(planner::shortfall(planner::plan(core::Yard::build(spec), request), target) > 0.0);
  }
  CHECK_NOTHROW(core::Yard::build(r.spec));
}

TEST_CASE("a target the demand cannot give is reported as not met, with the best yard", "[planner]") {
  const auto base = config::yard_spec(test::preset("small"));
  planner::SizeTarget target;
  target.throughput_window = 40.0;  // 100 arrivals in 5 hours can never leave at 40 an hour
  const auto r = planner::size_yard(base, request_of(100, core::PolicyKind::adaptive), target, 30);
  CHECK_FALSE(r.met);
  CHECK(r.stalled);
  CHECK(r.forecast.throughput_window < 20.0);
  CHECK(planner::shortfall(r.forecast, target) > 0.5);
  const auto capped = planner::size_yard(base, request_of(100, core::PolicyKind::adaptive), target, 2);
  CHECK_FALSE(capped.met);
  CHECK_FALSE(capped.stalled);
  int total = 0;
  for (int a : capped.added) total += a;
  CHECK(total == 2);
}

TEST_CASE("sizing for orchestrated's failure risk adds waiting room or bays", "[planner]") {
  const auto base = config::yard_spec(test::preset("medium"));
  const auto request = request_of(225, core::PolicyKind::orchestrated);
  REQUIRE(planner::plan(test::preset("medium"), request).failure_risk > 0.2);
  planner::SizeTarget target;
  target.throughput_drain = 1.0;
  target.max_failure_rate = 0.05;
  const auto r = planner::size_yard(base, request, target, 80);
  REQUIRE(r.met);
  CHECK(r.forecast.failure_risk <= 0.05);
}
