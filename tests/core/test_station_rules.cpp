#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/station_rules.hpp"

using namespace yard::core;

namespace {

VehicleState asking_at(VehicleId id, Cell gate, StationId station) {
  VehicleState v;
  v.vehicle = id;
  v.cell = gate;
  v.status = VehicleStatus::at_gate;
  v.station = station;
  v.entry_request = station;
  return v;
}

std::vector<VehicleId> admitted_ids(const StationStatus& s) {
  std::vector<VehicleId> ids;
  for (const auto& a : s.admitted) ids.push_back(a.vehicle);
  return ids;
}

}  // namespace

TEST_CASE("a station admits requests in id order while it has room, each to the lowest free bay",
          "[core][station_rules]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  const Cell gate = yard.station(wash).gate;
  StationStatus empty;
  empty.station = wash;

  SECTION("two bays, three asking: the two lowest ids get bays 0 and 1") {
    const std::vector<VehicleState> vehicles{asking_at(3, gate, wash), asking_at(5, gate, wash),
                                             asking_at(9, gate, wash)};
    const auto next = next_station_status(yard, wash, empty, vehicles, 10);
    CHECK(next.tick == 10);
    CHECK(next.capacity == 2);
    CHECK(admitted_ids(next) == std::vector<VehicleId>{3, 5});
    CHECK(next.admitted[0].bay == 0);
    CHECK(next.admitted[1].bay == 1);
  }
  SECTION("an occupant takes its bay; the one free bay goes to the lowest id asking") {
    const std::vector<VehicleState> vehicles{yard::test::inside(yard, 1, wash, 0, 9), asking_at(4, gate, wash),
                                             asking_at(6, gate, wash)};
    const auto next = next_station_status(yard, wash, empty, vehicles, 10);
    REQUIRE(next.occupants.size() == 1);
    CHECK(next.occupants[0].vehicle == 1);
    CHECK(admitted_ids(next) == std::vector<VehicleId>{4});
    CHECK(next.admitted[0].bay == 1);
  }
  SECTION("an admission lasts while the vehicle asks, over a lower id asking later") {
    StationStatus previous = empty;
    previous.admitted = {{7, 1}};
    const std::vector<VehicleState> vehicles{yard::test::inside(yard, 1, wash, 0, 9), asking_at(2, gate, wash),
                                             asking_at(7, gate, wash)};
    const auto next = next_station_status(yard, wash, previous, vehicles, 11);
    CHECK(admitted_ids(next) == std::vector<VehicleId>{7});
    CHECK(next.admitted[0].bay == 1);
  }
  SECTION("an admission ends when the vehicle stops asking") {
    StationStatus previous = empty;
    previous.admitted = {{7, 0}};
    VehicleState gone = asking_at(7, gate, wash);
    gone.entry_request = kNoStation;
    const auto next = next_station_status(yard, wash, previous, {gone}, 11);
    CHECK(next.admitted.empty());
  }
  SECTION("a vehicle asking another station is not admitted here") {
    const auto next = next_station_status(yard, wash, empty, {asking_at(3, gate, yard.station_id("inspect"))}, 10);
    CHECK(next.admitted.empty());
  }
}

TEST_CASE("legal steps: stay, one allowed move, through a station's gate and exit", "[core][station_rules]") {
  const Yard yard = yard::test::corridor_yard();
  const StationId wash = yard.station_id("wash");
  VehicleState road;
  road.vehicle = 1;
  road.status = VehicleStatus::driving;
  road.cell = Cell{5, 2};

  VehicleState stay = road;
  CHECK(legal_step(yard, road, stay));
  VehicleState next = road;
  next.cell = Cell{6, 2};
  CHECK(legal_step(yard, road, next));
  VehicleState jump = road;
  jump.cell = Cell{7, 2};
  CHECK_FALSE(legal_step(yard, road, jump));
  VehicleState into_wall = road;
  into_wall.cell = Cell{5, 3};
  CHECK_FALSE(legal_step(yard, road, into_wall));

  VehicleState at_gate = road;
  at_gate.cell = yard.station(wash).gate;
  at_gate.status = VehicleStatus::at_gate;
  CHECK(legal_step(yard, at_gate, yard::test::inside(yard, 1, wash, 0, 9)));
  CHECK_FALSE(legal_step(yard, road, yard::test::inside(yard, 1, wash, 0, 9)));  // not from its gate

  VehicleState out = road;
  out.cell = yard.station(wash).exit;
  CHECK(legal_step(yard, yard::test::inside(yard, 1, wash, 0, 9), out));
  out.cell = yard.station(wash).gate;
  CHECK_FALSE(legal_step(yard, yard::test::inside(yard, 1, wash, 0, 9), out));  // leaves by its exit only

  VehicleState outside;
  outside.vehicle = 1;
  VehicleState entering = road;
  entering.cell = yard.entrance();
  CHECK(legal_step(yard, outside, entering));
  CHECK_FALSE(legal_step(yard, outside, road));
  CHECK(legal_first_state(yard, outside));
  CHECK(legal_first_state(yard, entering));
  CHECK_FALSE(legal_first_state(yard, road));
}
