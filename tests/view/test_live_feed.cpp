// LiveFeed over the in-memory bus: a view that some participant never matched notices it
// from what it records, whichever host that is, and one the world never matched from the
// ticks others report decided.
#include <catch2/catch.hpp>

#include "test_yards.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/view/live_feed.hpp"

using namespace yard;

namespace {

constexpr std::uint64_t kRun = 9;

struct LiveRun {
  core::Yard yard = test::corridor_yard();
  std::shared_ptr<transport::InprocNetwork> network = transport::InprocNetwork::create();
  std::unique_ptr<transport::Bus> world = network->join();
  std::unique_ptr<transport::Bus> stations = network->join();
  std::unique_ptr<transport::Bus> vehicles = network->join();
  std::unique_ptr<transport::Bus> view_bus = network->join();

  /// `with_vehicles_host`: the host that claims every vehicle id is heard by the view.
  transport::Received<core::RunConfig> start(bool with_vehicles_host = true) {
    core::RunConfig run;
    run.run_id = kRun;
    run.yard_name = yard.name();
    run.yard_hash = yard.hash();
    run.vehicle_capacity = 4;
    world->publish(run);
    core::ParticipantStatus claim;
    claim.name = "stations";
    claim.role = core::ParticipantRole::stations;
    claim.tick = -1;
    claim.run_id = kRun;
    stations->publish(claim);
    if (with_vehicles_host) {
      core::ParticipantStatus host;
      host.name = "vehicles 0-3";
      host.role = core::ParticipantRole::vehicles;
      host.first_vehicle = 0;
      host.last_vehicle = 3;
      host.tick = -1;
      host.run_id = kRun;
      vehicles->publish(host);
    }
    std::vector<transport::Received<core::RunConfig>> configs;
    view_bus->receive(configs);
    REQUIRE(configs.size() == 1);
    return configs.back();
  }

  void open_tick(core::Tick k) { world->publish(core::TickMessage{k, 0, 0, 0, 0, false, kRun, {}, {}}); }

  /// Statuses of tick `k` from the stations host, for every station but `missing`.
  void statuses(core::Tick k, std::optional<core::StationId> missing = std::nullopt) {
    for (std::size_t i = 0; i < yard.stations().size(); ++i) {
      const auto id = static_cast<core::StationId>(i);
      if (id == missing) continue;
      core::StationStatus s;
      s.station = id;
      s.tick = k;
      s.capacity = static_cast<std::uint16_t>(yard.station(id).capacity);
      s.run_id = kRun;
      stations->publish(s);
    }
  }
};

}  // namespace

TEST_CASE("a live view knows when a tick it recorded lacks a station's status, and when it no longer does",
          "[view][live]") {
  LiveRun run;
  const auto config = run.start();
  view::LiveFeed feed(*run.view_bus, config, run.yard);
  REQUIRE(run.yard.stations().size() >= 2);

  // No vehicle has arrived, so every vehicle state is in; one station's status is not.
  run.open_tick(0);
  run.statuses(0, core::StationId{1});
  run.open_tick(1);
  feed.poll();
  CHECK(feed.timeline().newest() == 0);
  CHECK(feed.hears_less_than_run());
  CHECK(feed.incomplete_ticks() == 0);

  run.statuses(1);
  run.open_tick(2);
  feed.poll();
  CHECK(feed.timeline().newest() == 1);
  CHECK_FALSE(feed.hears_less_than_run());
}

TEST_CASE("a live view that no Tick reached knows it once a participant reports a tick decided", "[view][live]") {
  LiveRun run;
  const auto config = run.start();
  view::LiveFeed feed(*run.view_bus, config, run.yard);
  feed.poll();
  CHECK_FALSE(feed.hears_less_than_run());  // the run has not started: nothing to miss

  core::ParticipantStatus decided;
  decided.name = "stations";
  decided.role = core::ParticipantRole::stations;
  decided.tick = 0;
  decided.run_id = kRun;
  run.stations->publish(decided);  // Tick 0 went out, and never reached the view
  feed.poll();
  CHECK(feed.hears_less_than_run());

  run.open_tick(1);
  feed.poll();
  CHECK_FALSE(feed.hears_less_than_run());  // the world's ticks reach it now
}

TEST_CASE("a live view that never heard a host's claim knows it once ticks come", "[view][live]") {
  LiveRun run;
  const auto config = run.start(false);  // the vehicles host never matched the view
  view::LiveFeed feed(*run.view_bus, config, run.yard);
  // No vehicle has arrived, so every state the ticks announce is in; the claim is not.
  run.open_tick(0);
  run.statuses(0);
  run.open_tick(1);
  feed.poll();
  CHECK(feed.timeline().newest() == 0);
  CHECK(feed.hears_less_than_run());
}
