#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "yard/core/space_time_astar.hpp"

using namespace yard::core;

namespace {

struct Fixture {
  Yard yard = yard::test::corridor_yard();
  ReservationTable table{yard.cell_count()};
  SpaceTimeAStar astar{yard.cell_count(), 200};

  int at(int x, int y) const { return yard.index(Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)}); }
  PathQuery to_exit_from(int x, int y) const {
    PathQuery q;
    q.vehicle = 1;
    q.start_tick = 0;
    q.start_cell = at(x, y);
    q.target = kToExit;
    return q;
  }
  // Tick of the first time the plan is at `cell`, or -1.
  static int first_time_at(const PathPlan& p, int cell) {
    for (std::size_t i = 0; i < p.cells.size(); ++i) {
      if (p.cells[i] == cell) return static_cast<int>(i) + 1;
    }
    return -1;
  }
};

}  // namespace

TEST_CASE("reservation table: vertex reservations, holds and free_from", "[core][astar]") {
  ReservationTable t(10);
  t.reserve(3, 5, 7);
  CHECK(t.occupant(3, 5) == 7);
  CHECK(t.is_free(3, 4));
  CHECK_FALSE(t.free_from(3, 5));
  CHECK(t.free_from(3, 6));
  t.hold(4, 10, 2);
  CHECK(t.is_free(4, 9));
  CHECK(t.occupant(4, 10) == 2);
  CHECK(t.occupant(4, 1000) == 2);
  CHECK_FALSE(t.free_from(4, 0));
  t.release_hold(4);
  CHECK(t.is_free(4, 1000));
  t.clear();
  CHECK(t.is_free(3, 5));
}

TEST_CASE("free road: an optimal path, then off the road at the exit", "[core][astar]") {
  Fixture f;
  const PathPlan p = f.astar.plan(f.yard, f.to_exit_from(1, 2), f.table);
  REQUIRE(p.reached);
  // Ten moves along row 2 to the exit (11,2), then gone.
  REQUIRE(p.cells.size() == 11);
  CHECK(p.cells[9] == f.at(11, 2));
  CHECK(p.cells[10] == -1);
  for (int i = 0; i < 10; ++i) CHECK(p.cells[static_cast<std::size_t>(i)] == f.at(2 + i, 2));
}

TEST_CASE("waits for a crossing vehicle rather than detouring", "[core][astar]") {
  Fixture f;
  // Another vehicle passes (3,2) at tick 2, exactly when we would be there.
  f.table.reserve(f.at(3, 2), 2, 9);
  const PathPlan p = f.astar.plan(f.yard, f.to_exit_from(1, 2), f.table);
  REQUIRE(p.reached);
  CHECK(p.cells.size() == 12);  // one tick of waiting
  CHECK(Fixture::first_time_at(p, f.at(3, 2)) != 2);
  for (std::size_t i = 0; i < p.cells.size(); ++i) {
    if (p.cells[i] >= 0) CHECK(f.table.is_free(p.cells[i], static_cast<Tick>(i) + 1));
  }
}

TEST_CASE("never swaps cells with an oncoming vehicle", "[core][astar]") {
  Fixture f;
  // Oncoming vehicle: at (2,2) at tick 0, at (1,2) - our start - at tick 1, then (1,3).
  f.table.reserve(f.at(2, 2), 0, 9);
  f.table.reserve(f.at(1, 2), 1, 9);
  f.table.reserve(f.at(1, 3), 2, 9);
  const PathPlan p = f.astar.plan(f.yard, f.to_exit_from(1, 2), f.table);
  REQUIRE(p.reached);
  // Moving to (2,2) at tick 1 would swap; staying at (1,2) would collide. Only stepping down
  // to (1,3) is left, then back up behind the oncoming vehicle's way.
  CHECK(p.cells[0] != f.at(2, 2));
  CHECK(p.cells[0] != f.at(1, 2));
  CHECK(p.cells[0] == f.at(1, 3));
}

TEST_CASE("goal-hold: a cell held from some tick on cannot be passed after it", "[core][astar]") {
  Fixture f;
  // Someone stops at (6,2) from tick 5 for good; we would reach it at tick 5.
  f.table.hold(f.at(6, 2), 5, 9);
  const PathPlan p = f.astar.plan(f.yard, f.to_exit_from(1, 2), f.table);
  REQUIRE(p.reached);
  const int t = Fixture::first_time_at(p, f.at(6, 2));
  CHECK((t == -1 || t < 5));
  // The way round: down at x=1, along row 4, up at x=10: 2 + 9 + 2 + 1 = 14 moves.
  CHECK(p.cells.size() == 15);
}

TEST_CASE("station goal: waits at the gate until it may enter, gate kept for safety", "[core][astar]") {
  Fixture f;
  PathQuery q = f.to_exit_from(1, 2);
  q.target = f.yard.station_id("inspect");  // gate (4,2)
  q.earliest_inside = 10;
  const PathPlan p = f.astar.plan(f.yard, q, f.table);
  REQUIRE(p.reached);
  // At the gate from tick 3, inside at tick 10; the gate stays reserved through tick 10.
  CHECK(p.cells[2] == f.at(4, 2));
  CHECK(p.cells.size() == 10);
  CHECK(p.cells.back() == -1);
  CHECK(p.gate_release == 10);
  SpaceTimeAStar::reserve(q, p, f.table);
  CHECK(f.table.occupant(f.at(4, 2), 10) == 1);
  CHECK(f.table.is_free(f.at(4, 2), 11));
}

TEST_CASE("leaving a bay waits inside until the exit cell is free", "[core][astar]") {
  Fixture f;
  PathQuery q;
  q.vehicle = 1;
  q.start_tick = 0;
  q.start_cell = -1;
  q.entry_cell = f.at(5, 2);  // exit of the inspection station
  q.target = kToExit;
  for (Tick t = 1; t <= 3; ++t) f.table.reserve(f.at(5, 2), t, 9);
  const PathPlan p = f.astar.plan(f.yard, q, f.table);
  REQUIRE(p.reached);
  CHECK(p.cells[0] == -1);
  CHECK(p.cells[2] == -1);
  CHECK(p.cells[3] == f.at(5, 2));
}

TEST_CASE("out of reach: a partial path that ends where it may hold", "[core][astar]") {
  Fixture f;
  // Both ways to the exit are walled off for good at (9,2) and (10,3).
  f.table.hold(f.at(9, 2), 0, 8);
  f.table.hold(f.at(10, 3), 0, 9);
  const PathPlan p = f.astar.plan(f.yard, f.to_exit_from(1, 2), f.table);
  CHECK_FALSE(p.reached);
  REQUIRE_FALSE(p.cells.empty());
  CHECK(p.cells.back() == f.at(8, 2));  // as close as it can get
}

TEST_CASE("equal-cost alternatives are broken the same way every time", "[core][astar]") {
  Fixture f;
  const PathPlan a = f.astar.plan(f.yard, f.to_exit_from(1, 4), f.table);
  const PathPlan b = f.astar.plan(f.yard, f.to_exit_from(1, 4), f.table);
  CHECK(a.cells == b.cells);
  CHECK(a.reached);
}
