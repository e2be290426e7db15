#include <catch2/catch.hpp>

#include <algorithm>

#include "yard/core/yard.hpp"

using namespace yard::core;

namespace {

/// Two-way roads, two stations of charging (the bottleneck), one of every other kind.
YardSpec corridor_spec() {
  YardSpec spec;
  spec.name = "corridor";
  spec.map = {
      "############",  //
      "#CC#II#WW###",  //
      "E..........X",  //
      "#.########.#",  //
      "#..........#",  //
      "#LL#PP#DD###",  //
      "############",
  };
  auto station = [](const char* name, StationKind kind, char symbol, Cell gate, Cell exit) {
    return StationSpec{name, kind, symbol, 2, gate, exit};
  };
  spec.stations = {
      station("charge-1", StationKind::charging, 'C', {1, 2}, {2, 2}),
      station("inspect", StationKind::inspection, 'I', {4, 2}, {5, 2}),
      station("wash", StationKind::cleaning, 'W', {7, 2}, {8, 2}),
      station("load", StationKind::loading, 'L', {1, 4}, {2, 4}),
      station("park", StationKind::parking, 'P', {4, 4}, {5, 4}),
      station("charge-2", StationKind::charging, 'D', {7, 4}, {8, 4}),
  };
  return spec;
}

bool has_issue(const std::vector<YardIssue>& issues, const std::string& key, const std::string& words) {
  return std::any_of(issues.begin(), issues.end(),
                     [&](const YardIssue& i) { return i.key == key && i.message.find(words) != std::string::npos; });
}

}  // namespace

TEST_CASE("a yard knows its stations, their capacities and its bottleneck", "[core][yard]") {
  const Yard yard = Yard::build(corridor_spec());
  CHECK(yard.width() == 12);
  CHECK(yard.height() == 7);
  CHECK(yard.stations_of(StationKind::charging) == std::vector<StationId>{0, 5});
  CHECK(yard.capacity_of(StationKind::charging) == 4);
  CHECK(yard.capacity_of(StationKind::parking) == 2);
  CHECK(yard.station(yard.station_id("wash")).bays == std::vector<Cell>{{7, 1}, {8, 1}});
  CHECK_THROWS_AS(yard.station_id("nowhere"), std::out_of_range);
  // Table I's means: charging 4 bays / 60 min, inspection 2 / 10, cleaning and loading 2 / 20.
  CHECK(bound_per_hour(yard, StationKind::charging) == Approx(4.0));
  CHECK(bound_per_hour(yard, StationKind::inspection) == Approx(12.0));
  CHECK(bound_per_hour(yard, StationKind::cleaning) == Approx(6.0));
  CHECK(bound_per_hour(yard, StationKind::loading) == Approx(6.0));
  CHECK(bottleneck_kind(yard) == StationKind::charging);
}

TEST_CASE("moves follow the legend: two-way roads, an entrance nobody enters, an exit nobody leaves", "[core][yard]") {
  const Yard yard = Yard::build(corridor_spec());
  CHECK(yard.can_move({1, 2}, {2, 2}));
  CHECK(yard.can_move({2, 2}, {1, 2}));
  CHECK(yard.can_move(yard.entrance(), {1, 2}));
  CHECK_FALSE(yard.can_move({1, 2}, yard.entrance()));
  CHECK(yard.can_move({10, 2}, yard.exit()));
  for (Direction d : kDirections) CHECK(yard.move(yard.index(yard.exit()), d) == -1);
  CHECK_FALSE(yard.can_move({1, 2}, {1, 1}));  // a bay is off the road
  CHECK_FALSE(yard.can_move({1, 2}, {3, 2}));  // not a neighbour
  CHECK(yard.kind({1, 1}) == CellKind::bay);
  CHECK(yard.kind({-1, 0}) == CellKind::blocked);

  SECTION("one-way cells let vehicles out one way and refuse those coming against them") {
    YardSpec spec = corridor_spec();  // a loop: down on the right, west along the bottom, up on the left
    spec.map[3] = "#^########v#";
    spec.map[4] = "#.<<<<<<<<.#";
    const Yard one_way = Yard::build(spec);
    CHECK(one_way.can_move({5, 4}, {4, 4}));
    CHECK_FALSE(one_way.can_move({4, 4}, {5, 4}));
    CHECK(one_way.can_move({10, 2}, {10, 3}));
    CHECK_FALSE(one_way.can_move({10, 3}, {10, 2}));
    CHECK_FALSE(one_way.can_move({10, 4}, {10, 3}));  // against the southbound cell
  }
}

TEST_CASE("distance fields count ticks of driving to every gate and to the exit", "[core][yard]") {
  const Yard yard = Yard::build(corridor_spec());
  const int entrance = yard.index(yard.entrance());
  CHECK(yard.distance_to_gate(yard.station_id("charge-1"), entrance) == 1);
  CHECK(yard.distance_to_gate(yard.station_id("wash"), entrance) == 7);
  CHECK(yard.distance_to_gate(yard.station_id("load"), entrance) == 3);  // east, south, south
  CHECK(yard.distance_to_exit(entrance) == 11);
  CHECK(yard.distance_to_exit(yard.index(yard.exit())) == 0);
  CHECK(&yard.distance_field(kToExit) != &yard.distance_field(0));
  CHECK(yard.expected_circuit_travel_ticks() > 0);
}

TEST_CASE("validation lists every problem by key, and the digest changes with the yard", "[core][yard]") {
  CHECK(Yard::validate(corridor_spec()).empty());

  YardSpec bad = corridor_spec();
  bad.stations[0].capacity = 3;                  // two bay cells
  bad.stations[2].gate = {7, 0};                 // not a road cell
  bad.stations.erase(bad.stations.begin() + 3);  // no loading station, and 'L' names nothing
  const auto issues = Yard::validate(bad);
  CHECK(has_issue(issues, "stations[0].capacity", "capacity 3"));
  CHECK(has_issue(issues, "stations[2].gate", "road"));
  CHECK(issues.size() >= 4);
  CHECK_THROWS_AS(Yard::build(bad), YardError);

  YardSpec renamed = corridor_spec();
  renamed.stations[2].name = "wash-2";
  CHECK(Yard::build(renamed).hash() != Yard::build(corridor_spec()).hash());
  CHECK(Yard::build(corridor_spec()).hash() == Yard::build(corridor_spec()).hash());
}
