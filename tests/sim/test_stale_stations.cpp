// A stations host killed in a paced run: its stations are listed in
// Tick.stale_stations and admit nobody new; restarted, it carries on from the agreed status.
#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "../support/test_yards.hpp"
#include "../support/trace_checker.hpp"
#include "yard/agent/vehicle_host.hpp"
#include "yard/core/snapshot.hpp"
#include "yard/sim/world.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/fault_bus.hpp"
#include "yard/transport/inproc_bus.hpp"

using namespace yard;

namespace {

/// Who is inside which station after each tick, from a trace's vehicle lines.
struct InsideFromTrace {
  std::map<core::Tick, std::map<std::string, std::set<core::VehicleId>>> by_tick;
  std::vector<std::tuple<core::Tick, core::VehicleId, std::string>> entries;  // task starts
};

/// Throws away what `bus` received on every topic but StationStatus.
void drain_the_rest(transport::Bus& bus) {
  std::vector<core::RunConfig> a;
  std::vector<core::TickMessage> b;
  std::vector<core::Arrival> c;
  std::vector<core::TaskCompletion> d;
  std::vector<core::InspectionFailure> e;
  std::vector<core::VehicleState> f;
  std::vector<core::ParticipantStatus> g;
  bus.take(a);
  bus.take(b);
  bus.take(c);
  bus.take(d);
  bus.take(e);
  bus.take(f);
  bus.take(g);
}

/// A paced run at demand 80 with a stations host and a vehicles host, stations stopped after
/// 100 silent ticks.
sim::WorldConfig paced_with_two_hosts(core::PolicyKind policy, std::uint64_t seed) {
  sim::WorldConfig config;
  config.policy = policy;
  config.seed = seed;
  config.demand = 80;
  config.paced = true;
  config.participants = 2;
  config.station_stop_ticks = 100;
  return config;
}

InsideFromTrace read_inside(const std::string& trace) {
  InsideFromTrace out;
  std::map<core::VehicleId, std::string> inside;
  std::istringstream in(trace);
  std::string line;
  core::Tick current = -1;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["type"] == "task" && j["event"] == "start") {
      out.entries.emplace_back(j["t"].get<core::Tick>(), j["v"].get<core::VehicleId>(),
                               j["station"].get<std::string>());
    }
    if (j["type"] != "vehicle") continue;
    const auto t = j["t"].get<core::Tick>();
    for (; current < t; ++current) {
      if (current < 0) continue;
      auto& at = out.by_tick[current];
      for (const auto& [vehicle, station] : inside) at[station].insert(vehicle);
    }
    const auto status = j["status"].get<std::string>();
    const auto vehicle = j["v"].get<core::VehicleId>();
    if (status == "in_station" || status == "parked" || status == "failed_inspection")
      inside[vehicle] = j["station"].get<std::string>();
    else
      inside.erase(vehicle);
  }
  return out;
}

}  // namespace

TEST_CASE("a station host killed in a paced run admits nobody new, and restarted it recovers its occupancy",
          "[sim][stale]") {
  const auto yard = test::preset("small");
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated}) {
    DYNAMIC_SECTION(core::to_string(policy)) {
      auto network = transport::InprocNetwork::create();
      auto world_bus = network->join();
      auto vehicle_bus = network->join();
      auto probe = network->join();  // records every station status, as an outside observer
      const auto config = paced_with_two_hosts(policy, 23);
      std::ostringstream trace;
      sim::TraceWriter writer(trace);
      sim::World world(yard, *world_bus, config, &writer);
      agent::VehicleHostConfig all;
      all.policy.policy = policy;
      all.last = world.vehicle_capacity() - 1;
      agent::VehicleHost vehicles(yard, *vehicle_bus, all);
      // The stations host is killed (its participant gone) after the first tick from 5500 on
      // at which one of its stations has an admission out, and started again, as a new
      // participant, 400 ticks later: stopped after 100 silent ticks.
      std::optional<core::Tick> killed_after;
      constexpr core::Tick kDown = 400;
      auto station_bus = network->join();
      auto stations = std::make_unique<station::StationHost>(yard, *station_bus, test::every_station(yard));
      std::map<core::Tick, std::map<core::StationId, core::StationStatus>> statuses;
      world.start();
      core::Tick k = 0;
      for (;; ++k) {
        REQUIRE(k < 40'000);
        world.begin_tick(k);
        if (killed_after && k == *killed_after + 1) {
          stations.reset();
          station_bus.reset();
        }
        if (killed_after && k == *killed_after + kDown) {
          station_bus = network->join();
          stations = std::make_unique<station::StationHost>(yard, *station_bus, test::every_station(yard));
        }
        // Joining under way, it skips to the first whole tick it sees: up to two rounds.
        for (int round = 0; stations && round < 3 && !stations->step(k); ++round) {
        }
        REQUIRE(vehicles.step(k));
        const auto over = world.try_end_tick(k);
        std::vector<transport::Received<core::StationStatus>> heard;
        probe->receive(heard);
        for (const auto& r : heard) statuses[r.sample.tick][r.sample.station] = r.sample;
        if (!killed_after && k >= 5500) {
          for (const auto& [id, status] : statuses[k]) {
            if (!status.admitted.empty()) killed_after = k;
          }
        }
        drain_the_rest(*probe);
        if (over && *over) break;
      }
      world.finish(k);
      const auto& summary = world.summary();
      for (const auto& line : summary.incidents) UNSCOPED_INFO(line);
      INFO("stale station-ticks " << summary.stale_station_ticks << "; " << summary.cause);
      CHECK(summary.result == sim::RunResult::completed);
      CHECK(summary.collisions == 0);
      CHECK(summary.capacity_violations == 0);
      CHECK(summary.illegal_moves == 0);
      CHECK(summary.exited + summary.failed_inspections == summary.arrivals);
      const auto station_count = static_cast<std::uint32_t>(yard.stations().size());
      CHECK(summary.stopped_stations == station_count);
      CHECK(summary.recovered_stations == station_count);
      REQUIRE(killed_after);
      const core::Tick killed = *killed_after;
      CHECK(summary.stale_station_ticks >= station_count * (kDown - 2));
      std::istringstream in(trace.str());
      const auto report = test::check_trace(in);
      INFO((report.violations.empty() ? std::string() : report.violations.front()));
      CHECK(report.violation_count == 0);

      REQUIRE(stations);
      REQUIRE(stations->first_tick());
      const core::Tick back = *stations->first_tick();
      CHECK(back > killed + kDown);
      const auto inside = read_inside(trace.str());
      // From its last status on, only the admissions it had granted in it stood: a vehicle
      // that entered a station while it was gone was admitted there before the kill.
      std::size_t entered_while_gone = 0;
      std::size_t entered_after = 0;
      for (const auto& [t, vehicle, name] : inside.entries) {
        if (t > killed && t <= back) {
          ++entered_while_gone;
          const auto& last = statuses.at(killed).at(yard.station_id(name));
          INFO("vehicle " << vehicle << " entered " << name << " at tick " << t);
          CHECK(core::admits(last, vehicle));
        }
        if (t > back) ++entered_after;
      }
      CHECK(entered_after > 0);
      // Back, its first status counts exactly the vehicles that are inside.
      for (const auto& station : yard.stations()) {
        INFO(station.name << " at tick " << back);
        const auto& first = statuses.at(back).at(yard.station_id(station.name));
        std::set<core::VehicleId> occupants;
        for (const auto& o : first.occupants) occupants.insert(o.vehicle);
        const auto& at = inside.by_tick.at(back - 1);
        const auto truth = at.count(station.name) != 0U ? at.at(station.name) : std::set<core::VehicleId>{};
        CHECK(occupants == truth);
      }
      // The check above is not vacuous: admissions granted before the kill were used.
      CHECK(entered_while_gone > 0);
    }
  }
}

TEST_CASE("a restarted station host that never got an event of a tick it must decide is sent it again",
          "[sim][stale]") {
  // A host restarted under way matches the world's writers one topic at a time: Tick may
  // reach it before TaskCompletion does, and the completion of a tick it must decide is then
  // lost to it. Paced, the world moves on without it; only the world sending that tick again
  // lets it carry on. Here the restarted host loses one TaskCompletion in twenty.
  const auto yard = test::preset("small");
  auto network = transport::InprocNetwork::create();
  auto world_bus = network->join();
  auto vehicle_bus = network->join();
  const auto config = paced_with_two_hosts(core::PolicyKind::orchestrated, 31);
  std::ostringstream trace;
  sim::TraceWriter writer(trace);
  sim::World world(yard, *world_bus, config, &writer);
  agent::VehicleHostConfig all;
  all.policy.policy = config.policy;
  all.last = world.vehicle_capacity() - 1;
  agent::VehicleHost vehicles(yard, *vehicle_bus, all);
  constexpr core::Tick kKilled = 4000;
  constexpr core::Tick kRestarted = 4400;
  // Every 20 ticks, for the run loop's resend interval.
  constexpr core::Tick kLookEvery = 20;
  auto station_bus = network->join();
  auto stations = std::make_unique<station::StationHost>(yard, *station_bus, test::every_station(yard));
  transport::FaultPlan lossy;
  lossy.drop_by_topic["TaskCompletion"] = 0.05;
  lossy.seed = 7;
  core::Tick next = 0;  // the next tick the stations host decides: it goes at its own pace
  world.start();
  core::Tick k = 0;
  for (;; ++k) {
    REQUIRE(k < 40'000);
    world.begin_tick(k);
    if (k == kKilled) {
      stations.reset();
      station_bus.reset();
    }
    if (k == kRestarted) {
      station_bus = transport::with_faults(network->join(), lossy, "stations");
      stations = std::make_unique<station::StationHost>(yard, *station_bus, test::every_station(yard));
      next = k;
    }
    for (int round = 0; stations && next <= k && round < 3 * 40'000; ++round) {
      if (!stations->step(next)) break;
      ++next;
    }
    REQUIRE(vehicles.step(k));
    const auto over = world.try_end_tick(k);
    if (over && *over) break;
    if (k % kLookEvery == 0) (void)world.resend_to_hosts_behind();
  }
  world.finish(k);
  const auto& summary = world.summary();
  for (const auto& line : summary.incidents) UNSCOPED_INFO(line);
  INFO("stale station-ticks " << summary.stale_station_ticks << ", sent again " << summary.behind_resends << "; "
                              << summary.cause);
  REQUIRE(station_bus);
  // Not vacuous: the restarted host lost completions, and the world sent them again.
  CHECK(transport::fault_counts(*station_bus).dropped > 0);
  CHECK(summary.behind_resends > 0);
  CHECK(summary.result == sim::RunResult::completed);
  CHECK(summary.collisions == 0);
  CHECK(summary.capacity_violations == 0);
  CHECK(summary.illegal_moves == 0);
  CHECK(summary.exited + summary.failed_inspections == summary.arrivals);
  CHECK(summary.recovered_stations == summary.stopped_stations);
  // It decided every tick up to the end, late or not.
  CHECK(next >= k);
  std::istringstream in(trace.str());
  const auto report = test::check_trace(in);
  INFO((report.violations.empty() ? std::string() : report.violations.front()));
  CHECK(report.violation_count == 0);
}
