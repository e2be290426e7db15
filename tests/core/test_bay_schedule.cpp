// Which waiting vehicle takes a free bay once every task still to come is known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/bay_schedule.hpp"

using namespace yard;
using core::StationKind;

TEST_CASE("bay schedule: longest first puts each task on the bay that frees first", "[bay_schedule]") {
  core::BaySchedule schedule;
  schedule.now = 0;
  schedule.busy_until = {1};
  schedule.free_bays = 2;
  // 9 and 9 on the free bays, 8 after the busy one, then 6 and 2: the last ends at 15.
  CHECK(core::longest_first_end(schedule, {2, 9, 9, 8, 6}) == 15);
  CHECK(core::longest_first_end(schedule, {}) == 1);
  schedule.busy_until.clear();
  schedule.free_bays = 0;
  CHECK(core::longest_first_end(schedule, {4}) == 0);
}

TEST_CASE("bay schedule: the free bays go to the tasks that let everything end soonest", "[bay_schedule]") {
  core::BaySchedule schedule;
  schedule.now = 0;
  schedule.busy_until = {1};
  schedule.free_bays = 2;
  const std::vector<core::Tick> candidates{2, 9, 9, 8, 6};
  const auto order = core::finish_soonest_order(schedule, candidates);
  // Longest first ends at 15. Starting 8 now (then longest first) ends at 14, as does 6; the
  // tie goes to the longer. Then 9 and 2 both end at 14: the tie goes to the longer, and the
  // bays after these two go longest first.
  REQUIRE(order == std::vector<std::size_t>{3, 1, 2, 4, 0});
  core::BaySchedule after = schedule;
  after.free_bays = 0;
  after.busy_until = {1, candidates[order[0]], candidates[order[1]]};
  CHECK(core::longest_first_end(after, {9, 6, 2}) == 14);
}

TEST_CASE("bay schedule: a bay handed over as it frees is chosen for like a free one", "[bay_schedule]") {
  core::BaySchedule schedule;
  schedule.now = 0;
  schedule.busy_until = {1};
  schedule.free_bays = 1;
  schedule.handing_over = {0};
  CHECK(core::finish_soonest_order(schedule, {2, 9, 9, 8, 6}) == std::vector<std::size_t>{3, 1, 2, 4, 0});
  // Handed over at 10, the bay is best given the 6 (ending at 16): the first 9 goes on the
  // free bay, and the other 9, the 8 and the 2 on the bays freeing at 1, 9 and 10 end by 17.
  schedule.handing_over = {10};
  CHECK(core::finish_soonest_order(schedule, {2, 9, 9, 8, 6}) == std::vector<std::size_t>{1, 4, 2, 3, 0});
}

TEST_CASE("bay schedule: without free bays, or with one length only, the order is longest first", "[bay_schedule]") {
  core::BaySchedule schedule;
  schedule.now = 100;
  schedule.busy_until = {150, 120};
  schedule.later = {30};
  CHECK(core::finish_soonest_order(schedule, {5, 40, 40, 7}) == std::vector<std::size_t>{1, 2, 3, 0});
  schedule.free_bays = 3;
  CHECK(core::finish_soonest_order(schedule, {10, 10}) == std::vector<std::size_t>{0, 1});
  CHECK(core::finish_soonest_order(schedule, {}).empty());
}

TEST_CASE("bay schedule: charging's bays and the charges to come, from the vehicles of a tick", "[bay_schedule]") {
  const core::Yard yard = test::preset("small");
  const core::StationId charging = yard.station_id("charging-a");
  const core::StationId parking = yard.station_id("parking");
  const core::StationId cleaning = yard.station_id("cleaning");
  const core::TaskMask charge_and_load =
      static_cast<core::TaskMask>(core::task_bit(StationKind::charging) | core::task_bit(StationKind::loading));
  constexpr core::Tick kNow = 1000;
  std::vector<core::VehicleState> vehicles;
  std::vector<core::StationId> place;
  auto add = [&](core::VehicleState v, core::StationId at, core::Tick charge) {
    v.charge_remaining = charge;
    vehicles.push_back(v);
    place.push_back(at);
    return vehicles.size() - 1;
  };
  auto charging_now = test::inside(yard, 1, charging, 0, kNow);  // in since kNow - 10
  charging_now.remaining = charge_and_load;
  add(charging_now, charging, 300);
  auto done = test::inside(yard, 2, charging, 1, kNow);
  done.task_done = true;
  done.remaining = core::task_bit(StationKind::loading);
  add(done, charging, 0);
  auto heading = test::driving(3, yard.station(parking).exit, kNow);
  heading.remaining = charge_and_load;
  heading.path = std::vector<core::Cell>(5, heading.cell);
  add(heading, charging, 100);
  auto parked = test::inside(yard, 4, parking, 0, kNow);
  parked.remaining = charge_and_load;
  add(parked, parking, 200);
  auto failed = test::inside(yard, 5, parking, 1, kNow);
  failed.remaining = charge_and_load;
  failed.failed_inspection = true;
  add(failed, parking, 400);
  auto candidate = test::inside(yard, 6, parking, 2, kNow);
  candidate.remaining = charge_and_load;
  const std::size_t candidate_index = add(candidate, core::kNoStation, 250);
  auto cleaning_now = test::inside(yard, 7, cleaning, 0, kNow);
  cleaning_now.remaining = static_cast<core::TaskMask>(charge_and_load | core::task_bit(StationKind::cleaning));
  add(cleaning_now, cleaning, 50);

  const core::BaySchedule schedule = core::charging_schedule(yard, kNow, vehicles, place, {candidate_index});
  CHECK(schedule.now == kNow);
  std::vector<core::Tick> busy = schedule.busy_until;
  std::sort(busy.begin(), busy.end());
  CHECK(busy == std::vector<core::Tick>{kNow, kNow + 5 + 100, kNow - 10 + 300});
  CHECK(schedule.handing_over.empty());
  CHECK(schedule.free_bays == static_cast<std::size_t>(yard.capacity_of(StationKind::charging)) - 3);
  CHECK(schedule.later == std::vector<core::Tick>{200, 50});
}

TEST_CASE("bay schedule: a vehicle heading for a full station starts its charge as the first bay there frees",
          "[bay_schedule]") {
  const core::Yard yard = test::preset("small");
  const core::StationId charging = yard.station_id("charging-a");
  const core::StationId parking = yard.station_id("parking");
  const auto bays = yard.station(charging).capacity;
  constexpr core::Tick kNow = 1000;
  std::vector<core::VehicleState> vehicles;
  std::vector<core::StationId> place;
  for (int bay = 0; bay < bays; ++bay) {
    auto v = test::inside(yard, static_cast<core::VehicleId>(bay), charging, static_cast<std::int16_t>(bay), kNow);
    v.charge_remaining = 100 + 10 * bay;  // in since kNow - 10: frees at kNow + 90, + 100, ...
    vehicles.push_back(v);
    place.push_back(charging);
  }
  auto heading = test::driving(50, yard.station(parking).exit, kNow);
  heading.remaining = core::task_bit(StationKind::charging);
  heading.path = std::vector<core::Cell>(5, heading.cell);
  heading.charge_remaining = 300;
  vehicles.push_back(heading);
  place.push_back(charging);

  const core::BaySchedule schedule = core::charging_schedule(yard, kNow, vehicles, place, {}, {charging});
  CHECK(schedule.free_bays == static_cast<std::size_t>(yard.capacity_of(StationKind::charging) - bays));
  // The heading vehicle takes the bay freeing at kNow + 90; the one at kNow + 100 is handed over.
  CHECK(schedule.handing_over == std::vector<core::Tick>{kNow + 100});
  std::vector<core::Tick> busy = schedule.busy_until;
  std::sort(busy.begin(), busy.end());
  std::vector<core::Tick> expected{kNow + 90 + 300};
  for (int bay = 2; bay < bays; ++bay) expected.push_back(kNow + 90 + 10 * bay);
  std::sort(expected.begin(), expected.end());
  CHECK(busy == expected);
}
