// One tick of the adaptive plan on hand-made snapshots of the small preset, whose task order
// is inspection, cleaning, charging, loading (charging is its tightest kind).
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/core/adaptive.hpp"
#include "yard/core/station_rules.hpp"

using namespace yard;
using core::StationKind;

namespace {

constexpr core::Tick kTick = 1000;

const core::VehicleState& state_of(const core::TickPlan& plan, core::VehicleId id) {
  const auto it =
      std::find_if(plan.next.begin(), plan.next.end(), [&](const core::VehicleState& v) { return v.vehicle == id; });
  REQUIRE(it != plan.next.end());
  return *it;
}

StationKind kind_of(const core::Yard& yard, core::StationId station) {
  REQUIRE(station < yard.stations().size());
  return yard.station(station).kind;
}

/// Fills the free bays of every station of `kind`, up to `count` vehicles, with vehicles still
/// at work there (a charge for an hour more) and `remaining` left; ids from `next_id` on.
void fill(const core::Yard& yard, StationKind kind, int count, core::VehicleId& next_id,
          std::vector<core::VehicleState>& out, core::TaskMask remaining = core::task_bit(StationKind::loading)) {
  for (core::StationId s = 0; s < yard.stations().size() && count > 0; ++s) {
    if (yard.station(s).kind != kind) continue;
    for (int bay = 0; bay < yard.station(s).capacity && count > 0; ++bay) {
      const auto taken = [&](const core::VehicleState& v) {
        return core::is_inside(v) && v.station == s && v.bay == bay;
      };
      if (std::any_of(out.begin(), out.end(), taken)) continue;
      auto v = test::inside(yard, next_id++, s, static_cast<std::int16_t>(bay), kTick - 1);
      v.remaining = remaining;
      --count;
      if (kind == StationKind::charging) v.charge_remaining = core::ticks_from_seconds(3600.0);
      out.push_back(v);
    }
  }
}

/// A vehicle done in bay `bay` of `station`, with `remaining` tasks left.
core::VehicleState done_in(const core::Yard& yard, core::VehicleId id, const char* station, int bay,
                           core::TaskMask remaining, core::Tick charge) {
  auto v = test::inside(yard, id, yard.station_id(station), static_cast<std::int16_t>(bay), kTick - 1);
  v.task_done = true;
  v.remaining = remaining;
  v.charge_remaining = charge;
  return v;
}

constexpr core::TaskMask kChargeAndLoad =
    static_cast<core::TaskMask>(core::task_bit(StationKind::charging) | core::task_bit(StationKind::loading));

}  // namespace

TEST_CASE("adaptive: an arrival takes a free bay of the tightest kind ahead of its order, parking full or not",
          "[core][adaptive]") {
  const core::Yard yard = test::preset("small");
  std::vector<core::VehicleState> vehicles;
  core::VehicleId next_id = 100;

  SECTION("parking has room: the arrival goes to charging first") {
    const auto plan =
        core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles, {test::arrival(1, kTick)}));
    CHECK(kind_of(yard, state_of(plan, 1).assignment) == StationKind::charging);
  }
  SECTION("parking is full: the arrival still goes to charging first") {
    fill(yard, StationKind::parking, 30, next_id, vehicles);
    fill(yard, StationKind::charging, 12, next_id, vehicles, core::kAllTasks);
    const auto plan =
        core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles, {test::arrival(1, kTick)}));
    CHECK(kind_of(yard, state_of(plan, 1).assignment) == StationKind::charging);
  }
}

TEST_CASE("adaptive: all but one of the bottleneck's bays may hold vehicles ahead of their order without a place kept",
          "[core][adaptive]") {
  const core::Yard yard = test::preset("small");  // 14 charging bays, 30 parking bays
  std::vector<core::VehicleState> vehicles;
  core::VehicleId next_id = 100;
  fill(yard, StationKind::charging, 13, next_id, vehicles, core::kAllTasks);

  SECTION("parking full: the last charging bay stays with the vehicles in the task order") {
    fill(yard, StationKind::parking, 30, next_id, vehicles);
    const auto plan =
        core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles, {test::arrival(1, kTick)}));
    CHECK(kind_of(yard, state_of(plan, 1).assignment) == StationKind::inspection);
  }
  SECTION("one parking place free: the arrival takes the last charging bay, and that place is kept") {
    fill(yard, StationKind::parking, 29, next_id, vehicles);
    const auto plan =
        core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles, {test::arrival(1, kTick)}));
    CHECK(kind_of(yard, state_of(plan, 1).assignment) == StationKind::charging);
  }
  SECTION("the place kept for the fourteenth is left to it") {
    fill(yard, StationKind::parking, 29, next_id, vehicles);
    const std::size_t last_bay = vehicles.size();
    fill(yard, StationKind::charging, 1, next_id, vehicles, core::kAllTasks);
    // Vehicle 3, done in cleaning while charging is full, would make way for vehicle 4, which
    // waits for cleaning, if parking had a place that nobody keeps.
    vehicles.push_back(done_in(yard, 3, "cleaning", 0, kChargeAndLoad, 400));
    fill(yard, StationKind::cleaning, 9, next_id, vehicles);
    const core::TaskMask clean_on = static_cast<core::TaskMask>(kChargeAndLoad | core::task_bit(StationKind::cleaning));
    vehicles.push_back(done_in(yard, 4, "inspection", 0, clean_on, 400));
    SECTION("a done vehicle does not take it to make way") {
      const auto plan = core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
      CHECK(state_of(plan, 3).assignment == core::kNoStation);
    }
    SECTION("a vehicle that failed inspection, which needs parking for good, does") {
      auto failed = done_in(yard, 5, "inspection", 1, core::kAllTasks, 0);
      failed.failed_inspection = true;
      vehicles.push_back(failed);
      const auto plan = core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
      CHECK(kind_of(yard, state_of(plan, 5).assignment) == StationKind::parking);
    }
    SECTION("with one of the fourteen in the task order instead, nothing is kept and the done vehicle makes way") {
      auto& last = vehicles[last_bay];
      REQUIRE(kind_of(yard, last.station) == StationKind::charging);
      last.remaining = core::task_bit(StationKind::loading);
      const auto plan = core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
      CHECK(kind_of(yard, state_of(plan, 3).assignment) == StationKind::parking);
    }
  }
}

TEST_CASE("adaptive: a vehicle that took charging early and is done while inspection is full", "[core][adaptive]") {
  const core::Yard yard = test::preset("small");
  std::vector<core::VehicleState> vehicles;
  core::VehicleId next_id = 100;
  fill(yard, StationKind::inspection, 10, next_id, vehicles);
  fill(yard, StationKind::charging, 13, next_id, vehicles);  // one bay of charging-b stays free
  // Someone waits for a charging bay, which is what lets a done vehicle make way.
  vehicles.push_back(done_in(yard, 3, "cleaning", 0, kChargeAndLoad, 400));
  // The vehicle in bay 0 of charging-a took charging ahead of inspection and cleaning.
  auto& early = *std::find_if(vehicles.begin(), vehicles.end(), [&](const core::VehicleState& v) {
    return v.station == yard.station_id("charging-a") && v.bay == 0;
  });
  const core::TaskMask left = static_cast<core::TaskMask>(core::kAllTasks & ~core::task_bit(StationKind::charging));
  early = done_in(yard, 2, "charging-a", 0, left, 0);

  SECTION("goes to a free parking place") {
    fill(yard, StationKind::parking, 29, next_id, vehicles);
    const auto plan = core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
    CHECK(kind_of(yard, state_of(plan, 2).assignment) == StationKind::parking);
  }
  SECTION("waits in its bay while parking is full") {
    fill(yard, StationKind::parking, 30, next_id, vehicles);
    const auto plan = core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
    CHECK(state_of(plan, 2).assignment == core::kNoStation);
    CHECK(state_of(plan, 2).path.empty());
  }
}

TEST_CASE(
    "adaptive: charging's bays go to the vehicle that can leave in the arrival window, shortest charge first, "
    "and then longest first",
    "[core][adaptive]") {
  const core::Yard yard = test::preset("small");
  std::vector<core::VehicleState> vehicles;
  core::VehicleId next_id = 100;
  fill(yard, StationKind::charging, 13, next_id, vehicles);  // one charging bay is free
  const core::Tick hour = core::ticks_from_seconds(3600.0);
  vehicles.push_back(done_in(yard, 1, "cleaning", 0, kChargeAndLoad, hour / 2));
  vehicles.push_back(done_in(yard, 2, "cleaning", 1, kChargeAndLoad, hour));
  const core::Snapshot s = test::snapshot_at(yard, kTick, vehicles);
  core::OrchestratedConfig config;
  auto charges = [&](core::VehicleId id) {
    const auto plan = core::plan_adaptive_tick(yard, config, s);
    return state_of(plan, id).assignment != core::kNoStation;
  };
  SECTION("both can leave before the window ends") {
    config.peak_end = kTick + 2 * hour;
    CHECK(charges(1));
    CHECK_FALSE(charges(2));
  }
  SECTION("neither can: the longer charge first") {
    config.peak_end = kTick;
    CHECK(charges(2));
    CHECK_FALSE(charges(1));
  }
}

TEST_CASE("adaptive: a vehicle waiting for charging sets off before a charge ends, to be inside as the bay frees",
          "[core][adaptive]") {
  const core::Yard yard = test::preset("small");
  std::vector<core::VehicleState> vehicles;
  core::VehicleId next_id = 100;
  fill(yard, StationKind::charging, 14, next_id, vehicles);
  const core::StationId charging_a = yard.station_id("charging-a");
  const core::StationId parking = yard.station_id("parking");
  vehicles.push_back(done_in(yard, 1, "parking", 0, kChargeAndLoad, 600));
  const int drive = yard.distance_to_gate(charging_a, yard.index(yard.station(parking).exit));
  REQUIRE(drive > 0);
  REQUIRE(drive < core::kUnreachable);
  // An index, not a reference: a section adds vehicles.
  const auto ending_at = static_cast<std::size_t>(
      std::find_if(vehicles.begin(), vehicles.end(),
                   [&](const core::VehicleState& v) { return v.station == charging_a && v.bay == 0; }) -
      vehicles.begin());
  REQUIRE(ending_at < vehicles.size());
  const core::VehicleState ending = vehicles[ending_at];
  // The charge that frees charging-a's bay 0 just as the vehicle from parking could be inside,
  // were it to set off now: the occupant on the road the tick after its charge ends, the
  // station seeing it gone a tick later, the next vehicle inside the tick after that.
  const core::Tick just_in_time = kTick + drive + 1 - 3 - ending.status_since;
  const core::VehicleId occupant = ending.vehicle;
  auto plan_with_charge = [&](core::Tick charge) {
    vehicles[ending_at].charge_remaining = charge;
    return core::plan_adaptive_tick(yard, {}, test::snapshot_at(yard, kTick, vehicles));
  };

  SECTION("it would arrive before the bay frees: it waits where it is") {
    const auto plan = plan_with_charge(just_in_time + 1);
    CHECK(state_of(plan, 1).assignment == core::kNoStation);
    CHECK(state_of(plan, occupant).path.empty());
  }
  SECTION("it would arrive as the bay frees: the occupant's way out is committed, and it sets off") {
    const auto plan = plan_with_charge(just_in_time);
    const core::Tick charge_end = ending.status_since + just_in_time;
    // The occupant stays in its bay until its charge has ended, then leaves for loading.
    const auto& o = state_of(plan, occupant);
    REQUIRE(o.assignment < yard.stations().size());
    CHECK(kind_of(yard, o.assignment) == StationKind::loading);
    CHECK(o.cell == ending.cell);
    const auto out = std::find_if(o.path.begin(), o.path.end(), [](core::Cell c) { return c.on_grid(); });
    REQUIRE(out != o.path.end());
    const core::Tick out_on_road = kTick + 1 + static_cast<core::Tick>(out - o.path.begin());
    CHECK(out_on_road >= charge_end + 1);
    CHECK(*out == yard.station(charging_a).exit);
    // The next vehicle is inside no sooner than the station can have seen the bay free.
    const auto& w = state_of(plan, 1);
    REQUIRE(w.assignment == charging_a);
    const auto inside = std::find(w.path.begin() + 1, w.path.end(), core::kOffRoad);
    REQUIRE(inside != w.path.end());
    const core::Tick first_inside = kTick + 1 + static_cast<core::Tick>(inside - w.path.begin());
    CHECK(first_inside >= out_on_road + 2);
  }
  SECTION("the occupant would have nowhere to go when its charge ends: nobody sets off") {
    fill(yard, StationKind::loading, 16, next_id, vehicles);
    const auto plan = plan_with_charge(just_in_time);
    CHECK(state_of(plan, 1).assignment == core::kNoStation);
    CHECK(state_of(plan, occupant).path.empty());
  }
}
