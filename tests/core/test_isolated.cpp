#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/isolated.hpp"
#include "yard/core/station_rules.hpp"

using namespace yard::core;
using yard::test::snapshot_at;

namespace {

VehicleState outside(VehicleId id, Tick arrived) {
  VehicleState v;
  v.vehicle = id;
  v.tick = arrived;
  v.entry_tick = arrived;
  return v;
}

}  // namespace

TEST_CASE("isolated: the head of the queue enters when the entrance is free, and only the head", "[core][isolated]") {
  const Yard yard = yard::test::corridor_yard();
  const Snapshot s = snapshot_at(yard, 10, {outside(1, 4), outside(2, 6)});
  const IsolatedView view(yard, s);
  const VehicleState head = view.decide(1);
  CHECK(head.tick == 10);
  CHECK(head.cell == yard.entrance());
  CHECK(is_on_road(head));
  CHECK(head.assignment < yard.stations().size());
  CHECK(view.decide(2).status == VehicleStatus::waiting_outside);
  CHECK_THROWS_AS(view.decide(7), std::out_of_range);
}

TEST_CASE("isolated: nobody enters an occupied cell", "[core][isolated]") {
  const Yard yard = yard::test::corridor_yard();
  SECTION("the entrance taken, the head waits") {
    const Snapshot s = snapshot_at(yard, 10, {outside(1, 4), yard::test::driving(2, yard.entrance(), 9)});
    CHECK(IsolatedView(yard, s).decide(1).status == VehicleStatus::waiting_outside);
  }
  SECTION("the cell ahead taken, the one behind stays") {
    VehicleState behind = yard::test::driving(1, yard.entrance(), 9);
    VehicleState ahead = yard::test::driving(2, Cell{1, 2}, 9);
    ahead.status = VehicleStatus::at_gate;  // asking charge-1 at its gate
    ahead.station = yard.station_id("charge-1");
    ahead.assignment = ahead.station;
    ahead.entry_request = ahead.station;
    ahead.request_since = 9;
    const Snapshot s = snapshot_at(yard, 10, {behind, ahead});
    const IsolatedView view(yard, s);
    const VehicleState next = view.decide(1);
    CHECK(next.cell == yard.entrance());
  }
  SECTION("a stale vehicle may have made the one move nobody heard of: a stale one outside takes the entrance") {
    Snapshot s = snapshot_at(yard, 10, {outside(1, 4), outside(2, 6)});
    s.stale = {2};
    CHECK(IsolatedView(yard, s).decide(1).status == VehicleStatus::waiting_outside);
    s.stale.clear();
    CHECK(IsolatedView(yard, s).decide(1).cell == yard.entrance());
  }
}
