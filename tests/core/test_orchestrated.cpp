#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/orchestrated.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/station_rules.hpp"

using namespace yard::core;
using yard::test::arrival;
using yard::test::snapshot_at;

namespace {

const VehicleState& state_of(const TickPlan& plan, VehicleId id) {
  for (const auto& v : plan.next) {
    if (v.vehicle == id) return v;
  }
  FAIL("no vehicle " << id << " in the plan");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("an arrival makes everyone re-plan, and the head of the queue enters on a path to its station",
          "[core][orchestrated]") {
  const Yard yard = yard::test::corridor_yard();
  const Snapshot s = snapshot_at(yard, 5, {}, {arrival(1, 5)});
  const TickPlan plan = plan_tick(yard, OrchestratedConfig{}, s);
  CHECK(plan.replanned);
  CHECK(plan.snapshot_hash == hash(s));
  CHECK(plan.planned == 1);
  const VehicleState& head = state_of(plan, 1);
  CHECK(head.tick == 5);
  CHECK(head.status == VehicleStatus::driving);
  CHECK(head.cell == yard.entrance());
  REQUIRE(head.assignment < yard.stations().size());
  CHECK(yard.station(head.assignment).kind != StationKind::loading);  // loading comes last
  CHECK_FALSE(head.path.empty());
  CHECK(head.plan_hash == plan.snapshot_hash);
  CHECK_FALSE(head.plan_blocked);
}

TEST_CASE("without events every vehicle follows the path it broadcast", "[core][orchestrated]") {
  const Yard yard = yard::test::corridor_yard();
  VehicleState blocked;  // on its way to the wash, its plan short of it: re-planned
  blocked.vehicle = 1;
  blocked.tick = 19;
  blocked.cell = Cell{3, 2};
  blocked.status = VehicleStatus::driving;
  blocked.status_since = 10;
  blocked.remaining = task_bit(StationKind::cleaning);
  blocked.plan_blocked = true;
  const TickPlan replanned = plan_tick(yard, OrchestratedConfig{}, snapshot_at(yard, 20, {blocked}, {}));
  CHECK(replanned.replanned);
  const VehicleState& planned = state_of(replanned, 1);
  CHECK(planned.assignment == yard.station_id("wash"));
  CHECK(planned.cell == Cell{4, 2});
  REQUIRE(planned.path.size() >= 2);
  const TickPlan quiet = plan_tick(yard, OrchestratedConfig{}, snapshot_at(yard, 21, replanned.next, {}));
  CHECK_FALSE(quiet.replanned);
  CHECK(quiet.planned == 0);
  const VehicleState& moved = state_of(quiet, 1);
  CHECK(moved.cell == planned.path.front());
  CHECK(moved.path.size() + 1 == planned.path.size());
  CHECK(moved.plan_hash == planned.plan_hash);  // still the plan of tick 20
}

TEST_CASE("the plan is a function of the snapshot alone, whoever's scratch memory computes it",
          "[core][orchestrated]") {
  const Yard yard = yard::test::corridor_yard();
  const Snapshot s = snapshot_at(yard, 5, {}, {arrival(1, 5), arrival(2, 5), arrival(3, 5)});
  PlannerScratch own;
  const TickPlan a = plan_tick(yard, OrchestratedConfig{}, s);
  const TickPlan b = plan_tick(yard, OrchestratedConfig{}, s, own);
  const TickPlan c = plan_tick(yard, OrchestratedConfig{}, s, own);  // reused scratch
  CHECK(a.next == b.next);
  CHECK(b.next == c.next);
  CHECK(a.expansions == b.expansions);
  // Only the head of the queue enters; the others wait outside.
  CHECK(state_of(a, 1).cell == yard.entrance());
  CHECK(state_of(a, 2).status == VehicleStatus::waiting_outside);
  CHECK(state_of(a, 3).status == VehicleStatus::waiting_outside);
}

TEST_CASE("gate metering keeps the head outside while parking could not take everyone in the yard",
          "[core][orchestrated]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId park = yard.station_id("park");
  // Parking is full and one vehicle with tasks left drives the yard.
  VehicleState driving;
  driving.vehicle = 1;
  driving.tick = 9;
  driving.status = VehicleStatus::driving;
  driving.cell = Cell{3, 4};
  driving.status_since = 5;
  const Snapshot s =
      snapshot_at(yard, 10, {driving, yard::test::inside(yard, 2, park, 0, 9), yard::test::inside(yard, 3, park, 1, 9)},
                  {arrival(4, 10)});
  OrchestratedConfig metered;
  metered.meter_entrance = true;
  const TickPlan metered_plan = plan_tick(yard, metered, s);
  const VehicleState& held = state_of(metered_plan, 4);
  CHECK(held.status == VehicleStatus::waiting_outside);
  CHECK(held.assignment == kNoStation);
  const TickPlan free_plan = plan_tick(yard, OrchestratedConfig{}, s);
  const VehicleState& free = state_of(free_plan, 4);
  CHECK(free.cell == yard.entrance());
}

TEST_CASE("planned vehicles never share a cell", "[core][orchestrated]") {
  const Yard yard = yard::test::corridor_yard();
  std::vector<VehicleState> vehicles;
  std::vector<Arrival> arrivals{arrival(0, 0)};
  Snapshot s = snapshot_at(yard, 0, {}, arrivals);
  for (Tick k = 0; k < 200; ++k) {
    const TickPlan plan = plan_tick(yard, OrchestratedConfig{}, s);
    std::vector<int> on_cell(static_cast<std::size_t>(yard.cell_count()), 0);
    for (const auto& v : plan.next) {
      if (is_on_road(v)) CHECK(++on_cell[static_cast<std::size_t>(yard.index(v.cell))] == 1);
    }
    std::vector<Arrival> next_arrivals;
    if (k % 10 == 9 && k < 100) next_arrivals.push_back(arrival(static_cast<VehicleId>(k / 10 + 1), k + 1));
    s = snapshot_at(yard, k + 1, plan.next, next_arrivals);
  }
}

TEST_CASE("model paper reserves the arrival's path before circulating traffic of higher priority",
          "[core][orchestrated]") {
  // Small preset: the entrance (0,5) merges east into the northbound column at (1,5).
  const Yard yard = yard::test::preset("small");
  VehicleState arriving = yard::test::driving(1, yard.entrance(), 9);
  VehicleState circulating = yard::test::driving(2, Cell{1, 6}, 9);
  arriving.plan_blocked = circulating.plan_blocked = true;  // both are re-planned at 10
  arriving.trust_micro = 0;
  circulating.trust_micro = 10'000'000;  // the higher priority
  circulating.completed = 2;
  const Snapshot s = snapshot_at(yard, 10, {arriving, circulating});
  OrchestratedConfig config;
  const TickPlan by_priority = plan_tick(yard, config, s);
  CHECK(state_of(by_priority, 2).priority_micro > state_of(by_priority, 1).priority_micro);
  CHECK(state_of(by_priority, 2).cell == Cell{1, 5});
  CHECK(state_of(by_priority, 1).cell == yard.entrance());
  config.model = Model::paper;
  const TickPlan arrivals_first = plan_tick(yard, config, s);
  CHECK(state_of(arrivals_first, 1).cell == Cell{1, 5});
  CHECK(state_of(arrivals_first, 2).cell == Cell{1, 6});
  // Stations are still assigned in priority order: the same targets either way.
  CHECK(state_of(arrivals_first, 1).assignment == state_of(by_priority, 1).assignment);
  CHECK(state_of(arrivals_first, 2).assignment == state_of(by_priority, 2).assignment);
}
