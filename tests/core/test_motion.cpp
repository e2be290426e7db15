#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/motion.hpp"

using namespace yard::core;

namespace {

constexpr Tick kTick = 20;

/// The corridor's snapshot of kTick with `wash` admitting vehicle `admitted` to bay 1.
Snapshot wash_admits(const Yard& yard, VehicleId admitted) {
  Snapshot s = yard::test::snapshot_at(yard, kTick, {});
  StationStatus& wash = s.stations[yard.station_id("wash")];
  wash.admitted = {{admitted, 1}};
  return s;
}

VehicleState at_wash_gate(const Yard& yard, VehicleId id) {
  const StationId wash = yard.station_id("wash");
  VehicleState v = yard::test::driving(id, yard.station(wash).gate, kTick - 1);
  v.status = VehicleStatus::at_gate;
  v.station = wash;
  v.assignment = wash;
  v.entry_request = wash;
  v.path = {kOffRoad};
  return v;
}

}  // namespace

TEST_CASE("a vehicle at the gate enters the bay its station admitted it to", "[core][motion]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  const VehicleState v = at_wash_gate(yard, 4);

  const VehicleState in = advance_vehicle(yard, wash_admits(yard, 4), v, kOffRoad);
  CHECK(in.tick == kTick);
  CHECK(in.status == VehicleStatus::in_station);
  CHECK(in.station == wash);
  CHECK(in.bay == 1);
  CHECK(in.cell == yard.station(wash).bays[1]);
  CHECK(in.status_since == kTick);
  CHECK(in.path.empty());
  CHECK(in.assignment == kNoStation);
  CHECK(in.entry_request == kNoStation);
  CHECK_FALSE(in.task_done);
  CHECK(entering_now(wash_admits(yard, 4), v));

  SECTION("not admitted, it stays at the gate and asks to be planned again") {
    const VehicleState stays = advance_vehicle(yard, wash_admits(yard, 9), v, kOffRoad);
    CHECK_FALSE(entering_now(wash_admits(yard, 9), v));
    CHECK(stays.status == VehicleStatus::at_gate);
    CHECK(stays.cell == v.cell);
    CHECK(stays.plan_blocked);
    CHECK(stays.status_since == v.status_since);  // its status did not change
  }
  SECTION("a vehicle that failed inspection parks for good") {
    const StationId park = yard.station_id("park");
    VehicleState failed = v;
    failed.cell = yard.station(park).gate;
    failed.station = park;
    failed.failed_inspection = true;
    Snapshot s = yard::test::snapshot_at(yard, kTick, {});
    s.stations[park].admitted = {{4, 0}};
    const VehicleState parked = advance_vehicle(yard, s, failed, kOffRoad);
    CHECK(parked.status == VehicleStatus::failed_inspection);
    CHECK(parked.station == park);
    CHECK(parked.cell == yard.station(park).bays[0]);
  }
}

TEST_CASE("on the road a vehicle steps to the cell it was given, at a gate only if it is its own", "[core][motion]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  const Snapshot s = yard::test::snapshot_at(yard, kTick, {});
  VehicleState v = yard::test::driving(2, Cell{6, 2}, kTick - 1);

  SECTION("onto its assignment's gate: at_gate there, a new status") {
    v.assignment = wash;
    const VehicleState next = advance_vehicle(yard, s, v, yard.station(wash).gate);
    CHECK(next.status == VehicleStatus::at_gate);
    CHECK(next.station == wash);
    CHECK(next.status_since == kTick);
  }
  SECTION("over another station's gate: still driving, the status unchanged") {
    v.cell = Cell{3, 2};
    v.assignment = wash;
    const VehicleState next = advance_vehicle(yard, s, v, yard.station(yard.station_id("inspect")).gate);
    CHECK(next.status == VehicleStatus::driving);
    CHECK(next.station == kNoStation);
    CHECK(next.status_since == v.status_since);
  }
  SECTION("off the exit: gone") {
    v.cell = yard.exit();
    v.assignment = kToExit;
    const VehicleState gone = advance_vehicle(yard, s, v, kOffRoad);
    CHECK(gone.status == VehicleStatus::exited);
    CHECK(gone.cell == kOffRoad);
    CHECK(gone.assignment == kNoStation);
  }
  SECTION("kOffRoad anywhere else on the road: it stays where it is") {
    const VehicleState stays = advance_vehicle(yard, s, v, kOffRoad);
    CHECK(stays.cell == v.cell);
    CHECK(stays.status == VehicleStatus::driving);
    CHECK_FALSE(stays.plan_blocked);
  }
}

TEST_CASE("leaving a bay puts the vehicle on the exit cell with its task flags cleared", "[core][motion]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  VehicleState v = yard::test::inside(yard, 3, wash, 0, kTick - 1);
  v.task_done = true;
  v.assignment = yard.station_id("load");
  const VehicleState out = advance_vehicle(yard, yard::test::snapshot_at(yard, kTick, {}), v, yard.station(wash).exit);
  CHECK(out.status == VehicleStatus::driving);
  CHECK(out.cell == yard.station(wash).exit);
  CHECK(out.bay == -1);
  CHECK_FALSE(out.task_done);
  CHECK(out.station == kNoStation);
  CHECK(out.status_since == kTick);
}

TEST_CASE("following a path takes its next cell and asks the gate one tick ahead", "[core][motion]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  const Snapshot s = yard::test::snapshot_at(yard, kTick, {});
  VehicleState v = yard::test::driving(5, Cell{5, 2}, kTick - 1);
  v.assignment = wash;
  v.path = {Cell{6, 2}, yard.station(wash).gate, kOffRoad};

  const VehicleState one = follow_path(yard, s, v);
  CHECK(one.cell == Cell{6, 2});
  CHECK(one.path.size() == 2);
  CHECK(one.entry_request == wash);  // its gate is the next cell
  CHECK(one.request_since == kTick);

  SECTION("the request is withdrawn once the path no longer leads through the gate") {
    VehicleState turned = one;
    turned.path = {Cell{6, 2}};
    turned.assignment = yard.station_id("charge-2");
    Snapshot later = s;
    later.tick = kTick + 1;
    const VehicleState withdrawn = follow_path(yard, later, turned);
    CHECK(withdrawn.entry_request == kNoStation);
    CHECK(withdrawn.request_since == kTick + 1);
  }
  SECTION("without a path it stays where it is") {
    VehicleState idle = v;
    idle.path.clear();
    CHECK(follow_path(yard, s, idle).cell == v.cell);
  }
}

TEST_CASE("a planned path puts its first cell next and keeps the rest to broadcast", "[core][motion]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  const Snapshot s = yard::test::snapshot_at(yard, kTick, {});
  const VehicleState current = yard::test::driving(8, Cell{4, 2}, kTick - 1);
  VehicleState planned = current;
  planned.assignment = wash;
  PathPlan plan;
  plan.cells = {yard.index(Cell{5, 2}), yard.index(Cell{6, 2}), yard.index(yard.station(wash).gate), -1};
  plan.reached = true;

  const VehicleState next = take_planned_path(yard, s, current, planned, plan);
  CHECK(next.cell == Cell{5, 2});
  CHECK(next.path == std::vector<Cell>{Cell{6, 2}, yard.station(wash).gate, kOffRoad});
  CHECK_FALSE(next.plan_blocked);
  CHECK(next.entry_request == kNoStation);  // the gate is two cells away

  SECTION("a plan that falls short of its target is flagged for the next tick's planning") {
    plan.reached = false;
    CHECK(take_planned_path(yard, s, current, planned, plan).plan_blocked);
  }
}
