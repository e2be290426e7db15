#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "yard/core/assignment.hpp"

using namespace yard::core;

namespace {

AssignmentRequest on_road(const Yard& yard, VehicleId id, Cell at, TaskMask remaining) {
  AssignmentRequest r;
  r.vehicle = id;
  r.from_cell = yard.index(at);
  r.remaining = remaining;
  return r;
}

}  // namespace

TEST_CASE("loading is eligible only after the other three tasks", "[core][assignment]") {
  CHECK(eligible_kinds(kAllTasks).size() == 3);
  CHECK(eligible_kinds(task_bit(StationKind::loading)) == std::vector<StationKind>{StationKind::loading});
  CHECK(eligible_kinds(static_cast<TaskMask>(task_bit(StationKind::loading) | task_bit(StationKind::cleaning))) ==
        std::vector<StationKind>{StationKind::cleaning});
  CHECK(eligible_kinds(0).empty());
}

TEST_CASE("assignment steps 1-4", "[core][assignment]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId charge1 = yard.station_id("charge-1");
  const StationId charge2 = yard.station_id("charge-2");
  const StationId inspect = yard.station_id("inspect");
  const StationId wash = yard.station_id("wash");
  const StationId load = yard.station_id("load");
  const StationId park = yard.station_id("park");
  std::vector<int> used(yard.stations().size(), 0);

  SECTION("step 3: the nearest station it may enter, by road distance") {
    // From (6,2) the inspection gate (4,2) is 2 away, cleaning (7,2) 1, charging-1 5.
    auto out = assign_stations(yard, {on_road(yard, 1, Cell{6, 2}, kAllTasks)}, used);
    CHECK(out[0].target == wash);
    CHECK(used[wash] == 1);
  }
  SECTION("step 1: a previous assignment with room is kept even if another is nearer") {
    auto r = on_road(yard, 1, Cell{6, 2}, kAllTasks);
    r.previous = charge1;
    auto out = assign_stations(yard, {r}, used);
    CHECK(out[0].target == charge1);
  }
  SECTION("step 1: a previous assignment whose station is full is dropped") {
    used[charge1] = 2;
    auto r = on_road(yard, 1, Cell{6, 2}, task_bit(StationKind::charging));
    r.previous = charge1;
    auto out = assign_stations(yard, {r}, used);
    CHECK(out[0].target == charge2);
  }
  SECTION("step 2: prerequisites: loading waits for the other three") {
    auto out = assign_stations(
        yard,
        {on_road(yard, 1, Cell{2, 4},
                 static_cast<TaskMask>(task_bit(StationKind::loading) | task_bit(StationKind::inspection)))},
        used);
    CHECK(out[0].target == inspect);
    auto last = assign_stations(yard, {on_road(yard, 2, Cell{9, 2}, task_bit(StationKind::loading))}, used);
    CHECK(last[0].target == load);
  }
  SECTION("step 4: no eligible station with room: parking; none there either: stranded") {
    used[inspect] = 2;
    auto out = assign_stations(yard,
                               {on_road(yard, 1, Cell{3, 2}, task_bit(StationKind::inspection)),
                                on_road(yard, 2, Cell{3, 2}, task_bit(StationKind::inspection)),
                                on_road(yard, 3, Cell{3, 2}, task_bit(StationKind::inspection))},
                               used);
    CHECK(out[0].target == park);
    CHECK(out[1].target == park);
    CHECK(out[2].target == kNoStation);
  }
  SECTION("capacity is consumed in priority order") {
    auto out = assign_stations(yard,
                               {on_road(yard, 5, Cell{3, 2}, task_bit(StationKind::inspection)),
                                on_road(yard, 1, Cell{3, 2}, task_bit(StationKind::inspection)),
                                on_road(yard, 9, Cell{3, 2}, task_bit(StationKind::inspection))},
                               used);
    CHECK(out[0].target == inspect);
    CHECK(out[1].target == inspect);
    CHECK(out[2].target == park);
  }
  SECTION("a place already given is not taken by a newcomer with a higher score") {
    used[inspect] = 1;
    auto newcomer = on_road(yard, 1, Cell{3, 2}, task_bit(StationKind::inspection));
    auto holder = on_road(yard, 2, Cell{9, 4}, task_bit(StationKind::inspection));
    holder.previous = inspect;
    auto out = assign_stations(yard, {newcomer, holder}, used);
    CHECK(out[0].target == park);
    CHECK(out[1].target == inspect);
  }
  SECTION("read literally, a newcomer with a higher score takes the place of a vehicle driving there") {
    used[inspect] = 1;
    auto newcomer = on_road(yard, 1, Cell{3, 2}, task_bit(StationKind::inspection));
    auto holder = on_road(yard, 2, Cell{9, 4}, task_bit(StationKind::inspection));
    holder.previous = inspect;
    auto out = assign_stations_literally(yard, {newcomer, holder}, used);
    CHECK(out[0].target == inspect);
    CHECK(out[1].target == park);
    CHECK(used[inspect] == 2);
    CHECK(used[park] == 1);
  }
  SECTION("read literally, a vehicle at its gate keeps its station, and one keeps a previous station with room") {
    used[inspect] = 2;  // the committed one among them
    auto at_gate = on_road(yard, 3, Cell{4, 2}, task_bit(StationKind::inspection));
    at_gate.previous = inspect;
    at_gate.committed = true;
    auto keeper = on_road(yard, 4, Cell{6, 2}, kAllTasks);
    keeper.previous = charge1;
    auto newcomer = on_road(yard, 5, Cell{3, 2}, task_bit(StationKind::inspection));
    auto out = assign_stations_literally(yard, {at_gate, keeper, newcomer}, used);
    CHECK(out[0].target == inspect);
    CHECK(out[1].target == charge1);
    CHECK(out[2].target == park);
    CHECK(used[inspect] == 2);
  }
  SECTION("a vehicle parked with nowhere to go stays parked without taking a second place") {
    used[park] = 2;
    used[inspect] = 2;
    AssignmentRequest parked = on_road(yard, 4, yard.station(park).exit, task_bit(StationKind::inspection));
    parked.inside = park;
    parked.previous = park;
    auto out = assign_stations(yard, {parked}, used);
    CHECK(out[0].target == park);
    CHECK(used[park] == 2);
  }
  SECTION("all tasks done: the exit; failed inspection: parking") {
    auto done = on_road(yard, 1, Cell{3, 2}, 0);
    auto failed = on_road(yard, 2, Cell{3, 2}, task_bit(StationKind::loading));
    failed.failed_inspection = true;
    auto out = assign_stations(yard, {done, failed}, used);
    CHECK(out[0].target == kToExit);
    CHECK(out[1].target == park);
  }
}
