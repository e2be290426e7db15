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

TEST_CASE("isolated: at the entrance, model yardmesh gives way to circulating traffic and model paper takes it",
          "[core][isolated]") {
  // Small preset: the entrance (0,5) merges east into the northbound column at (1,5), which
  // a circulating vehicle on (1,6) wants as well.
  const Yard yard = yard::test::preset("small");
  REQUIRE(yard.entrance() == Cell{0, 5});
  const VehicleState arriving = yard::test::driving(1, yard.entrance(), 9);
  const VehicleState circulating = yard::test::driving(2, Cell{1, 6}, 9);
  const Snapshot s = snapshot_at(yard, 10, {arriving, circulating});
  SECTION("yardmesh") {
    const IsolatedView view(yard, s, Model::yardmesh);
    CHECK(view.decide(1).cell == yard.entrance());
    CHECK(view.decide(2).cell == Cell{1, 5});
  }
  SECTION("paper") {
    const IsolatedView view(yard, s, Model::paper);
    CHECK(view.decide(1).cell == Cell{1, 5});
    CHECK(view.decide(2).cell == Cell{1, 6});
  }
  SECTION("with nobody at the entrance, both models let the column flow") {
    const Snapshot alone = snapshot_at(yard, 10, {circulating});
    CHECK(IsolatedView(yard, alone, Model::paper).decide(2).cell == Cell{1, 5});
    CHECK(IsolatedView(yard, alone, Model::yardmesh).decide(2).cell == Cell{1, 5});
  }
}
