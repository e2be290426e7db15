// The stale-peer rule of paced runs (docs/design.md, section 5): a vehicle whose state of tick k-1 has not
// reached the world when tick k opens is listed as stale; everyone plans around every cell
// it could be in and it holds still. Throughput may fall; safety may not.
#include <catch2/catch.hpp>
#include <sstream>

#include "../support/test_yards.hpp"
#include "../support/trace_checker.hpp"
#include "yard/agent/vehicle_host.hpp"
#include "yard/core/isolated.hpp"
#include "yard/core/orchestrated.hpp"
#include "yard/core/station_rules.hpp"
#include "yard/sim/world.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/inproc_bus.hpp"

using namespace yard;

namespace {

struct PacedOutcome {
  sim::RunSummary summary;
  std::string trace;
  std::uint64_t late_ticks = 0;
};

/// A paced run over inproc in which the host of the upper half of the vehicle ids decides
/// some ticks only after the world has opened the next one, as a vehicle computer that
/// falls behind. The world never waits for it: the clock is the loop.
/// `stop_late`: yardsim declares the late host's vehicles stopped at once (as with a very
/// short --stop-after), so they must come back by themselves when heard from again.
PacedOutcome run_with_late_host(const core::Yard& yard, core::PolicyKind policy, std::uint64_t seed,
                                std::uint32_t demand, const std::function<bool(core::Tick)>& late,
                                bool stop_late = false) {
  auto network = transport::InprocNetwork::create();
  auto world_bus = network->join();
  auto station_bus = network->join();
  auto early_bus = network->join();
  auto late_bus = network->join();
  sim::WorldConfig config;
  config.policy = policy;
  config.seed = seed;
  config.demand = demand;
  config.paced = true;
  config.participants = 3;
  std::ostringstream trace;
  sim::TraceWriter writer(trace);
  sim::World world(yard, *world_bus, config, &writer);
  station::StationHost stations(yard, *station_bus, test::every_station(yard));
  const auto split = world.vehicle_capacity() / 2;
  agent::VehicleHostConfig lower;
  lower.policy.policy = policy;
  lower.last = split - 1;
  agent::VehicleHostConfig upper = lower;
  upper.first = split;
  upper.last = world.vehicle_capacity() - 1;
  agent::VehicleHost early(yard, *early_bus, lower);
  agent::VehicleHost behind(yard, *late_bus, upper);
  PacedOutcome outcome;
  world.start();
  std::optional<core::Tick> owed;  // a tick the late host has not decided yet
  core::Tick k = 0;
  for (;; ++k) {
    REQUIRE(k < 40'000);
    world.begin_tick(k);
    if (owed) REQUIRE(behind.step(*std::exchange(owed, std::nullopt)));
    REQUIRE(stations.step(k));
    REQUIRE(early.step(k));
    if (late(k)) {
      owed = k;
      ++outcome.late_ticks;
    } else {
      REQUIRE(behind.step(k));
    }
    const auto over = world.try_end_tick(k);
    if (over && *over) break;
    if (stop_late && owed) {
      // Stopped and checked as held before the late states come in: only a state of a tick
      // already checked can bring them back.
      (void)world.stop_silent(world.oldest_open_tick());
      const auto after = world.try_end_tick(k);
      if (after && *after) break;
    }
  }
  world.finish(k);
  outcome.summary = world.summary();
  outcome.trace = trace.str();
  return outcome;
}

void check_safe(const PacedOutcome& run) {
  INFO("late ticks " << run.late_ticks << ", stale vehicle-ticks " << run.summary.stale_vehicle_ticks);
  CHECK(run.summary.result == sim::RunResult::completed);
  CHECK(run.summary.collisions == 0);
  CHECK(run.summary.capacity_violations == 0);
  CHECK(run.summary.illegal_moves == 0);
  CHECK(run.summary.stale_vehicle_ticks > 0);
  CHECK(run.summary.exited + run.summary.failed_inspections == run.summary.arrivals);
  std::istringstream in(run.trace);
  const auto report = test::check_trace(in);
  INFO((report.violations.empty() ? std::string() : report.violations.front()));
  CHECK(report.violation_count == 0);
}

void check_late_host(core::PolicyKind policy) {
  const auto yard = test::preset("small");
  // About one tick in four late, in bursts of up to three in a row.
  auto late = [](core::Tick k) { return k % 4 == 1 || k % 29 < 3; };
  const auto run = run_with_late_host(yard, policy, 11, 80, late);
  check_safe(run);
  // Someone really was late, often: this is not a lockstep run in disguise.
  CHECK(run.late_ticks > 1000);
}

}  // namespace

TEST_CASE("a host that falls behind in a paced run is planned around: no collision, run completes", "[sim][stale]") {
  check_late_host(core::PolicyKind::orchestrated);
}

// The other two policies are in the slow set, so that the sanitizer build runs one of three.
TEST_CASE("a host that falls behind in a paced run is planned around, isolated and metered", "[sim][stale][slow]") {
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated_metered}) {
    DYNAMIC_SECTION(core::to_string(policy)) {
      check_late_host(policy);
    }
  }
}

TEST_CASE("vehicles stopped while their host was only slow come back when it is heard from", "[sim][stale]") {
  const auto yard = test::preset("small");
  auto network = transport::InprocNetwork::create();
  auto world_bus = network->join();
  auto station_bus = network->join();
  auto early_bus = network->join();
  auto late_bus = network->join();
  auto last_bus = network->join();
  sim::WorldConfig config;
  config.seed = 12;
  config.demand = 80;
  config.paced = true;
  config.participants = 4;
  std::ostringstream trace;
  sim::TraceWriter writer(trace);
  sim::World world(yard, *world_bus, config, &writer);
  station::StationHost stations(yard, *station_bus, test::every_station(yard));
  // The slow host serves ids 20-39, which have all arrived by tick 5000 (ids go by arrival):
  // once they are stopped, yardsim waits for none of its vehicles.
  REQUIRE(world.vehicle_capacity() > 60);
  agent::VehicleHostConfig first;
  first.last = 19;
  agent::VehicleHostConfig middle = first;
  middle.first = 20;
  middle.last = 39;
  agent::VehicleHostConfig rest = first;
  rest.first = 40;
  rest.last = world.vehicle_capacity() - 1;
  agent::VehicleHost early(yard, *early_bus, first);
  agent::VehicleHost behind(yard, *late_bus, middle);
  agent::VehicleHost others(yard, *last_bus, rest);
  world.start();
  core::Tick k = 0;
  std::optional<bool> over;
  for (;; ++k) {
    REQUIRE(k < 40'000);
    if (k > 0) {
      over = world.try_end_tick(k - 1);  // what yardsim's loop does until the clock opens k
      if (over && *over) break;
    }
    world.begin_tick(k);
    REQUIRE(stations.step(k));
    REQUIRE(early.step(k));
    REQUIRE(others.step(k));
    over = world.try_end_tick(k);
    if (over && *over) break;
    if (k == 5000) {
      // Its states of 5000 are slow to come: yardsim gives up on them and checks the tick
      // without them, just before they arrive. From then on every state of this host
      // arrives in time but after yardsim has checked that tick with what it had.
      (void)world.stop_silent(world.oldest_open_tick());
      over = world.try_end_tick(k);
      if (over && *over) break;
    }
    REQUIRE(behind.step(k));
  }
  world.finish(k);
  const auto& summary = world.summary();
  CHECK(summary.stopped_vehicles > 0);
  CHECK(summary.recovered_vehicles == summary.stopped_vehicles);
  CHECK(summary.result == sim::RunResult::completed);
  CHECK(summary.collisions == 0);
  CHECK(summary.capacity_violations == 0);
  CHECK(summary.exited + summary.failed_inspections == summary.arrivals);
}

TEST_CASE("without late hosts a paced world gives the lockstep trace", "[sim][stale]") {
  const auto yard = test::preset("small");
  const auto on_time =
      run_with_late_host(yard, core::PolicyKind::orchestrated, 4, 60, [](core::Tick) { return false; });
  CHECK(on_time.summary.stale_vehicle_ticks == 0);
  CHECK(on_time.summary.collisions == 0);
  // The same run in lockstep (yardsim run in one process).
  auto network = transport::InprocNetwork::create();
  auto world_bus = network->join();
  auto station_bus = network->join();
  auto vehicle_bus = network->join();
  sim::WorldConfig config;
  config.policy = core::PolicyKind::orchestrated;
  config.seed = 4;
  config.demand = 60;
  std::ostringstream trace;
  sim::TraceWriter writer(trace);
  sim::World world(yard, *world_bus, config, &writer);
  station::StationHost stations(yard, *station_bus, test::every_station(yard));
  agent::VehicleHostConfig host;
  agent::VehicleHost vehicles(yard, *vehicle_bus, host);
  world.start();
  core::Tick k = 0;
  for (;; ++k) {
    world.begin_tick(k);
    REQUIRE(stations.step(k));
    REQUIRE(vehicles.step(k));
    if (world.end_tick(k)) break;
    REQUIRE(k < 40'000);
  }
  world.finish(k);
  CHECK(trace.str() == on_time.trace);
}

TEST_CASE("a vehicle host killed in a paced run leaves stopped obstacles, and restarted it takes them over",
          "[sim][stale]") {
  const auto yard = test::preset("small");
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated}) {
    DYNAMIC_SECTION(core::to_string(policy)) {
      auto network = transport::InprocNetwork::create();
      auto world_bus = network->join();
      auto station_bus = network->join();
      auto early_bus = network->join();
      sim::WorldConfig config;
      config.policy = policy;
      config.seed = 21;
      config.demand = 80;
      config.paced = true;
      config.participants = 3;
      std::ostringstream trace;
      sim::TraceWriter writer(trace);
      sim::World world(yard, *world_bus, config, &writer);
      station::StationHost stations(yard, *station_bus, test::every_station(yard));
      const auto split = world.vehicle_capacity() / 2;
      agent::VehicleHostConfig lower;
      lower.policy.policy = policy;
      lower.last = split - 1;
      agent::VehicleHostConfig upper = lower;
      upper.first = split;
      upper.last = world.vehicle_capacity() - 1;
      agent::VehicleHost early(yard, *early_bus, lower);
      // The upper host runs from the start, is killed at tick 5500 (its participant gone) and
      // started again, as a new participant, at tick 5900. Ids go by arrival, so by then the
      // upper half has vehicles in the yard.
      constexpr core::Tick kKilled = 5500;
      constexpr core::Tick kRestarted = 5900;
      auto late_bus = network->join();
      auto behind = std::make_unique<agent::VehicleHost>(yard, *late_bus, upper);
      std::size_t in_yard_when_killed = 0;
      world.start();
      core::Tick k = 0;
      int open_rounds = 0;  // rounds the oldest open tick has waited: the stand-in for --stop-after
      std::optional<core::Tick> owed;
      for (;; ++k) {
        REQUIRE(k < 40'000);
        world.begin_tick(k);
        REQUIRE(stations.step(k));
        REQUIRE(early.step(k));
        if (k == kKilled) {
          in_yard_when_killed = behind->active_agents();
          behind.reset();
          late_bus.reset();
        }
        if (k == kRestarted) {
          late_bus = network->join();
          behind = std::make_unique<agent::VehicleHost>(yard, *late_bus, upper);
        }
        if (behind) {
          if (owed) REQUIRE(behind->step(*std::exchange(owed, std::nullopt)));
          // Back, it is late now and then too: a vehicle of its own that left on a late tick
          // is stale for a tick and must not come back.
          if (k > kRestarted + 20 && k % 4 == 1) {
            owed = k;
          } else {
            // Joining under way, it skips to the first whole tick it sees: up to two rounds.
            for (int round = 0; round < 3 && !behind->step(k); ++round) {
            }
          }
        }
        const auto over = world.try_end_tick(k);
        if (over && *over) break;
        open_rounds = world.oldest_open_tick() <= k ? open_rounds + 1 : 0;
        if (open_rounds >= 3) (void)world.stop_silent(world.oldest_open_tick());
      }
      world.finish(k);
      const auto& summary = world.summary();
      INFO("stopped " << summary.stopped_vehicles << ", recovered " << summary.recovered_vehicles << ", stale "
                      << summary.stale_vehicle_ticks);
      for (const auto& line : summary.incidents) INFO(line);
      REQUIRE(in_yard_when_killed > 0);
      CHECK(summary.result == sim::RunResult::completed);
      CHECK(summary.collisions == 0);
      CHECK(summary.capacity_violations == 0);
      CHECK(summary.illegal_moves == 0);
      CHECK(summary.stopped_vehicles >= in_yard_when_killed);
      CHECK(summary.recovered_vehicles == summary.stopped_vehicles);
      CHECK(summary.exited + summary.failed_inspections == summary.arrivals);
      CHECK(behind->recovered() > 0);
      CHECK(behind->first_tick() > kRestarted);
      std::istringstream in(trace.str());
      const auto report = test::check_trace(in);
      INFO((report.violations.empty() ? std::string() : report.violations.front()));
      CHECK(report.violation_count == 0);
      CHECK(report.exited == summary.exited);
      CHECK(report.exited <= report.vehicles);
    }
  }
}

namespace {

/// A snapshot of tick `k` in the small yard with vehicle 1 stale at `stale_at`, vehicle 2
/// fresh one cell behind it on the same lane, heading for the exit.
core::Snapshot lane_snapshot(const core::Yard& yard, core::Tick k, core::Cell stale_at, core::Cell behind) {
  core::Snapshot s;
  s.tick = k;
  auto on_road = [&](core::VehicleId id, core::Cell c, core::Tick t) {
    core::VehicleState v;
    v.vehicle = id;
    v.tick = t;
    v.cell = c;
    v.status = core::VehicleStatus::driving;
    v.remaining = 0;
    v.assignment = core::kToExit;
    v.entry_tick = 0;
    return v;
  };
  s.vehicles = {on_road(1, stale_at, k - 3), on_road(2, behind, k - 1)};
  s.stale = {1};
  core::canonicalize(s, yard);
  return s;
}

}  // namespace

TEST_CASE("the stale-peer rule keeps every planned move off the cells a stale vehicle may be in", "[core][stale]") {
  const auto yard = test::preset("small");
  // Two road cells where the second can drive into the first.
  int ahead = -1;
  int behind = -1;
  for (int c = 0; c < yard.cell_count() && ahead < 0; ++c) {
    if (!yard.drivable(yard.cell(c)) || yard.cell(c) == yard.exit() || yard.cell(c) == yard.entrance()) continue;
    for (core::Direction d : core::kDirections) {
      const int n = yard.move(c, d);
      if (n >= 0 && yard.cell(n) != yard.exit() && yard.cell(n) != yard.entrance()) {
        behind = c;
        ahead = n;
        break;
      }
    }
  }
  REQUIRE(ahead >= 0);
  const auto snapshot = lane_snapshot(yard, 100, yard.cell(ahead), yard.cell(behind));
  const auto region = core::stale_cells(yard, snapshot.vehicles.front());
  REQUIRE(std::find(region.begin(), region.end(), ahead) != region.end());

  const auto plan = core::plan_tick(yard, core::OrchestratedConfig{}, snapshot);
  CHECK(plan.replanned);
  const auto* fresh = core::find_vehicle(plan.next, 2);
  REQUIRE(fresh != nullptr);
  // It may stay or go elsewhere, never into a cell where the stale vehicle may be.
  CHECK((fresh->cell == yard.cell(behind) ||
         std::find(region.begin(), region.end(), yard.index(fresh->cell)) == region.end()));
  CHECK(fresh->cell != yard.cell(ahead));

  const core::IsolatedView view(yard, snapshot);
  const auto isolated = view.decide(2);
  CHECK(isolated.cell != yard.cell(ahead));

  // And the stale vehicle itself holds where it really is, whatever the others assume.
  agent::VehicleAgent agent(1);
  core::Snapshot before = snapshot;
  before.tick = 99;
  before.stale.clear();
  before.vehicles = {snapshot.vehicles.front()};
  before.vehicles.front().tick = 98;
  const auto real = agent.decide(yard, before, agent::PolicyOptions{}, nullptr, nullptr);
  const auto held = agent.decide(yard, snapshot, agent::PolicyOptions{}, nullptr, nullptr);
  CHECK(held.cell == real.cell);
  CHECK(held.tick == 100);
  CHECK(held.plan_blocked);
  CHECK(held.path.empty());
}
