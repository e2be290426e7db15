#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/snapshot.hpp"

using namespace yard::core;
using yard::test::arrival;
using yard::test::driving;

namespace {

Snapshot three_vehicles_in_arrival_order() {
  Snapshot s;
  s.tick = 8;
  s.vehicles = {driving(4, Cell{3, 2}, 7), driving(1, Cell{6, 2}, 7), driving(2, Cell{9, 2}, 7)};
  s.arrivals = {arrival(9, 8), arrival(6, 8)};
  return s;
}

}  // namespace

TEST_CASE("a canonical snapshot and its hash do not depend on arrival order", "[core][snapshot]") {
  const Yard yard = yard::test::corridor_yard();
  Snapshot a = three_vehicles_in_arrival_order();
  Snapshot b = a;
  std::reverse(b.vehicles.begin(), b.vehicles.end());
  std::reverse(b.arrivals.begin(), b.arrivals.end());
  canonicalize(a, yard);
  canonicalize(b, yard);
  CHECK(a.vehicles.front().vehicle == 1);
  CHECK(a.arrivals.front().vehicle == 6);
  CHECK(a.stations.size() == yard.stations().size());  // missing stations get an empty status
  CHECK(hash(a) == hash(b));

  SECTION("any field of any sample changes the hash") {
    Snapshot moved = a;
    moved.vehicles[1].cell = Cell{4, 2};
    CHECK(hash(moved) != hash(a));
    Snapshot later = a;
    later.arrivals[0].charge_need += 1;
    CHECK(hash(later) != hash(a));
    Snapshot stale = a;
    stale.stale = {2};
    CHECK(hash(stale) != hash(a));
  }
}

TEST_CASE("the vehicles of a tick: previous states with the events applied, then arrivals", "[core][snapshot]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  Snapshot s = three_vehicles_in_arrival_order();
  VehicleState washing;
  washing.vehicle = 3;
  washing.tick = 7;
  washing.status = VehicleStatus::in_station;
  washing.station = wash;
  washing.bay = 0;
  washing.cell = yard.station(wash).bays[0];
  VehicleState gone = driving(5, kOffRoad, 7);
  gone.status = VehicleStatus::exited;
  s.vehicles.push_back(washing);
  s.vehicles.push_back(gone);
  TaskCompletion done;
  done.vehicle = 3;
  done.station = wash;
  done.tick = 8;
  s.completions = {done};
  canonicalize(s, yard);

  const auto vehicles = vehicles_at_tick(yard, s);
  std::vector<VehicleId> ids;
  for (const auto& v : vehicles) ids.push_back(v.vehicle);
  CHECK(ids == std::vector<VehicleId>{1, 2, 3, 4, 6, 9});  // the exited one is left out
  for (const auto& v : vehicles) CHECK(v.tick == 8);
  const VehicleState* washed = find_vehicle(vehicles, 3);
  REQUIRE(washed != nullptr);
  CHECK(washed->task_done);
  CHECK((washed->remaining & task_bit(StationKind::cleaning)) == 0);
  CHECK(washed->completed == 1);
  const VehicleState* arrived = find_vehicle(vehicles, 9);
  REQUIRE(arrived != nullptr);
  CHECK(arrived->status == VehicleStatus::waiting_outside);
  CHECK(arrived->charge_remaining == 40);
  CHECK(arrived->entry_tick == 8);

  SECTION("a completion for another station, or a second one, changes nothing") {
    Snapshot again = s;
    again.vehicles = {apply_events(yard, s, s.vehicles[2])};
    const VehicleState twice = apply_events(yard, again, again.vehicles[0]);
    CHECK(twice.completed == 1);
    TaskCompletion elsewhere = done;
    elsewhere.station = yard.station_id("inspect");
    Snapshot wrong = s;
    wrong.completions = {elsewhere};
    CHECK_FALSE(apply_events(yard, wrong, washing).task_done);
  }
}

TEST_CASE("the head of the queue outside is the earliest arrival, lowest id on ties", "[core][snapshot]") {
  std::vector<VehicleState> outside;
  for (auto [id, tick] : {std::pair<VehicleId, Tick>{7, 3}, {2, 5}, {4, 3}}) {
    VehicleState v = arrived_vehicle(arrival(id, tick));
    outside.push_back(v);
  }
  outside.push_back(driving(1, Cell{2, 2}, 3));  // in the yard: not in the queue
  const VehicleState* head = outside_queue_head(outside);
  REQUIRE(head != nullptr);
  CHECK(head->vehicle == 4);
  CHECK(outside_queue_head({driving(1, Cell{2, 2}, 3)}) == nullptr);
}

TEST_CASE("a stale vehicle may be on its cell or one move from it, nowhere else", "[core][snapshot]") {
  const Yard yard = yard::test::corridor_yard();
  const auto on_road = stale_cells(yard, driving(1, Cell{5, 2}, 7));
  CHECK(on_road == std::vector<int>{yard.index(Cell{4, 2}), yard.index(Cell{5, 2}), yard.index(Cell{6, 2})});
  CHECK(stale_cells(yard, arrived_vehicle(arrival(2, 3))) == std::vector<int>{yard.index(yard.entrance())});
  VehicleState washing;
  washing.status = VehicleStatus::in_station;
  washing.station = yard.station_id("wash");
  washing.bay = 0;
  CHECK(stale_cells(yard, washing) == std::vector<int>{yard.index(yard.station(washing.station).exit)});
}
