// Validation of received samples (docs/design.md, section 5 "Faults"): every bad sample is dropped and
// counted by reason, and a hostile participant in a live run changes nothing.
#include <catch2/catch.hpp>

#include <sstream>

#include "../support/rogue.hpp"
#include "../support/test_yards.hpp"
#include "yard/agent/vehicle_host.hpp"
#include "yard/sim/run.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/validation.hpp"

using namespace yard;
using transport::Rejection;
using transport::Verdict;

namespace {

constexpr transport::SenderId kWorld = 1;
constexpr transport::SenderId kHost = 2;
constexpr transport::SenderId kStranger = 3;

core::RunConfig test_run(const core::Yard& yard) {
  core::RunConfig run;
  run.run_id = 77;
  run.yard_name = yard.name();
  run.yard_hash = yard.hash();
  run.vehicle_capacity = 10;
  return run;
}

core::VehicleState on_road(core::Cell cell, core::Tick tick) {
  core::VehicleState s;
  s.vehicle = 4;
  s.tick = tick;
  s.cell = cell;
  s.status = core::VehicleStatus::driving;
  s.entry_tick = 0;
  s.trust_micro = 5'000'000;
  s.run_id = 77;
  return s;
}

template <typename T>
transport::Received<T> from(T sample, transport::SenderId sender) {
  return {std::move(sample), sender};
}

}  // namespace

TEST_CASE("each kind of bad sample is dropped and counted under its reason", "[transport][validation]") {
  const auto yard = test::corridor_yard();
  transport::MessageValidator v(yard);
  CHECK(v.check(from(on_road({3, 2}, 1), kHost), nullptr) == Verdict::hold);  // before joining
  v.join(test_run(yard), kWorld);
  v.saw_tick(5);
  core::ParticipantStatus claim;
  claim.name = "vehicles 0-9";
  claim.role = core::ParticipantRole::vehicles;
  claim.first_vehicle = 0;
  claim.last_vehicle = 9;
  REQUIRE(v.check(from(claim, kHost)) == Verdict::accept);
  core::ParticipantStatus stations;
  stations.name = "stations";
  stations.role = core::ParticipantRole::stations;
  REQUIRE(v.check(from(stations, kHost + 10)) == Verdict::accept);

  const auto before = on_road({3, 2}, 4);
  CHECK(v.check(from(on_road({4, 2}, 5), kHost), &before) == Verdict::accept);
  CHECK(v.check(from(on_road({3, 2}, 5), kHost), &before) == Verdict::accept);

  auto rejected_for = [&](auto received, Rejection reason, const core::VehicleState* previous = nullptr) {
    const auto was = v.counts()[reason];
    Verdict verdict;
    if constexpr (std::is_same_v<decltype(received), transport::Received<core::VehicleState>>) {
      verdict = v.check(received, previous);
    } else {
      verdict = v.check(received);
    }
    return verdict == Verdict::reject && v.counts()[reason] == was + 1;
  };
  auto state = [&](auto change) {
    auto s = on_road({4, 2}, 5);
    change(s);
    return from(s, kHost);
  };
  CHECK(rejected_for(state([](auto& s) { s.run_id = 78; }), Rejection::wrong_run));
  CHECK(rejected_for(from(on_road({4, 2}, 5), kStranger), Rejection::wrong_sender));
  CHECK(rejected_for(state([](auto& s) { s.vehicle = 10; }), Rejection::unknown_vehicle));
  CHECK(rejected_for(state([](auto& s) { s.assignment = 40; }), Rejection::unknown_station));
  CHECK(rejected_for(state([](auto& s) { s.cell = {3, 99}; }), Rejection::cell_off_grid));
  CHECK(rejected_for(state([](auto& s) { s.cell = {0, 0}; }), Rejection::cell_not_road));
  CHECK(rejected_for(state([](auto& s) { s.cell = {9, 2}; }), Rejection::impossible_move, &before));
  CHECK(rejected_for(state([](auto& s) { s.path = {{5, 2}, {9, 4}}; }), Rejection::bad_path));
  CHECK(rejected_for(state([](auto& s) { s.path = {{5, 2}, {5, 1}}; }), Rejection::bad_path));
  CHECK(rejected_for(state([](auto& s) { s.trust_micro = -1; }), Rejection::out_of_range));
  CHECK(rejected_for(state([](auto& s) { s.status = static_cast<core::VehicleStatus>(9); }), Rejection::out_of_range));
  CHECK(rejected_for(state([](auto& s) { s.tick = 7; }), Rejection::from_the_future));
  // A path through a station (off the road and back on) is fine.
  CHECK(v.check(state([](auto& s) { s.path = {{5, 2}, core::kOffRoad, {8, 2}}; }), &before) == Verdict::accept);

  core::TickMessage tick{6, 0, 0, 0, 0, false, 77, {}, {}};
  CHECK(v.check(from(tick, kWorld)) == Verdict::accept);
  CHECK(rejected_for(from(tick, kHost), Rejection::wrong_sender));
  // A paced tick's stale list: known vehicles, ascending, no more than were expected.
  core::TickMessage paced{6, 0, 0, 0, 3, false, 77, {1, 4}, {}};
  CHECK(v.check(from(paced, kWorld)) == Verdict::accept);
  paced.stale = {4, 1};
  CHECK(rejected_for(from(paced, kWorld), Rejection::out_of_range));
  paced.stale = {1, 1};
  CHECK(rejected_for(from(paced, kWorld), Rejection::out_of_range));
  paced.stale = {1, 2, 3, 4};
  CHECK(rejected_for(from(paced, kWorld), Rejection::out_of_range));
  paced.stale = {1, 10};
  CHECK(rejected_for(from(paced, kWorld), Rejection::unknown_vehicle));
  // And its stale stations: known ones, ascending.
  paced.stale = {1, 4};
  const auto last_station = static_cast<core::StationId>(yard.stations().size() - 1);
  paced.stale_stations = {0, last_station};
  CHECK(v.check(from(paced, kWorld)) == Verdict::accept);
  paced.stale_stations = {last_station, 0};
  CHECK(rejected_for(from(paced, kWorld), Rejection::out_of_range));
  paced.stale_stations = {0, 0};
  CHECK(rejected_for(from(paced, kWorld), Rejection::out_of_range));
  paced.stale_stations = {static_cast<core::StationId>(last_station + 1)};
  CHECK(rejected_for(from(paced, kWorld), Rejection::unknown_station));
  tick.tick = 9;
  CHECK(rejected_for(from(tick, kWorld), Rejection::from_the_future));
  core::RunConfig other = test_run(yard);
  other.run_id = 1;
  CHECK(rejected_for(from(other, kStranger), Rejection::wrong_run));
  CHECK(rejected_for(from(core::Arrival{4, 5, 10, 20'000'000, 77}, kWorld), Rejection::out_of_range));
  CHECK(rejected_for(from(core::TaskCompletion{4, 99, 5, 77}, kWorld), Rejection::unknown_station));

  core::StationStatus status;
  status.station = 0;
  status.tick = 5;
  status.capacity = 2;
  status.run_id = 77;
  CHECK(v.check(from(status, kHost + 10)) == Verdict::accept);
  status.capacity = 50;
  CHECK(rejected_for(from(status, kHost + 10), Rejection::out_of_range));
  status.capacity = 2;
  CHECK(v.check(from(status, kStranger)) == Verdict::hold);  // not a stations host (yet)

  auto overlapping = claim;
  overlapping.name = "vehicles 5-6";
  overlapping.first_vehicle = 5;
  overlapping.last_vehicle = 6;
  CHECK(rejected_for(from(overlapping, kStranger), Rejection::conflicting_claim));
  CHECK(rejected_for(from(stations, kStranger), Rejection::conflicting_claim));
  v.close_roster();
  auto newcomer = stations;
  newcomer.name = "stations elsewhere";
  CHECK(rejected_for(from(newcomer, kStranger), Rejection::conflicting_claim));
  CHECK(v.counts().total() == 28);  // 7 of them stale lists
  CHECK(v.counts().describe().find("bad_path 2") != std::string::npos);
}

TEST_CASE("a rogue participant in a live run changes nothing and is counted", "[sim][validation]") {
  const auto yard = test::preset("small");
  auto run = [&](bool with_rogue, transport::RejectionCounts& rejected, std::map<std::string, std::uint64_t>& sent) {
    auto network = transport::InprocNetwork::create();
    auto world_bus = network->join();
    auto station_bus = network->join();
    auto vehicle_bus = network->join();
    auto rogue_bus = network->join();
    sim::WorldConfig config;
    config.policy = core::PolicyKind::orchestrated;
    config.seed = 5;
    config.demand = 60;
    std::ostringstream trace;
    sim::TraceWriter writer(trace);
    sim::World world(yard, *world_bus, config, &writer);
    std::vector<core::StationId> all;
    for (std::size_t i = 0; i < yard.stations().size(); ++i) all.push_back(static_cast<core::StationId>(i));
    station::StationHost stations(yard, *station_bus, all);
    agent::VehicleHostConfig host;
    host.policy.policy = config.policy;
    agent::VehicleHost vehicles(yard, *vehicle_bus, host);
    testing::Rogue rogue(yard, *rogue_bus, 99);
    world.start();
    core::Tick k = 0;
    for (;; ++k) {
      world.begin_tick(k);
      rogue.listen();
      if (with_rogue && k >= 10) rogue.attack();
      REQUIRE(stations.step(k));
      REQUIRE(vehicles.step(k));
      if (world.end_tick(k)) break;
      REQUIRE(k < 20'000);
    }
    world.finish(k);
    rejected = world.summary().rejected;
    rejected += stations.rejections();
    rejected += vehicles.rejections();
    sent = rogue.sent();
    CHECK(world.summary().result == sim::RunResult::completed);
    CHECK(world.summary().collisions == 0);
    CHECK(world.summary().capacity_violations == 0);
    CHECK(world.summary().illegal_moves == 0);
    return trace.str();
  };
  transport::RejectionCounts clean_rejected, rogue_rejected;
  std::map<std::string, std::uint64_t> clean_sent, rogue_sent;
  const auto clean = run(false, clean_rejected, clean_sent);
  const auto attacked = run(true, rogue_rejected, rogue_sent);
  CHECK(clean_rejected.total() == 0);
  CHECK(rogue_sent["teleport"] > 100);
  CHECK(attacked == clean);
  INFO("dropped: " << rogue_rejected.describe());
  for (std::size_t i = 0; i < transport::kRejectionKinds; ++i) {
    const auto reason = static_cast<Rejection>(i);
    INFO(transport::to_string(reason));
    // In one process messages are never bytes, so none can be undecodable (transport tests).
    if (reason == Rejection::undecodable) {
      CHECK(rogue_rejected[reason] == 0);
    } else {
      CHECK(rogue_rejected[reason] > 0);
    }
  }
}

TEST_CASE("a state that comes before its host's claim waits for it, and one nobody claims expires",
          "[transport][validation]") {
  const auto yard = test::corridor_yard();
  auto network = transport::InprocNetwork::create();
  auto world = network->join();
  auto host = network->join();
  auto stranger = network->join();
  auto receiver = network->join();
  transport::LockstepInbox inbox(*receiver, yard);
  core::RunConfig run = test_run(yard);
  world->publish(run);
  inbox.poll();
  REQUIRE(inbox.joined());
  world->publish(core::TickMessage{0, 0, 0, 0, 0, false, 77, {}, {}});
  world->publish(core::TickMessage{1, 0, 0, 0, 1, false, 77, {}, {}});
  host->publish(on_road({3, 2}, 0));
  auto impostor = on_road({3, 2}, 0);
  impostor.vehicle = 7;
  stranger->publish(impostor);
  inbox.poll();
  CHECK(inbox.vehicle_state_count(0) == 0);  // no claim yet: held
  CHECK(inbox.rejections().total() == 0);
  core::ParticipantStatus claim;
  claim.name = "vehicles 0-9";
  claim.role = core::ParticipantRole::vehicles;
  claim.first_vehicle = 0;
  claim.last_vehicle = 9;
  host->publish(claim);
  inbox.poll();
  CHECK(inbox.vehicle_state_count(0) == 1);  // the host's own, now claimed
  CHECK(inbox.vehicle_states(0).front().vehicle == 4);
  CHECK(inbox.rejections()[Rejection::wrong_sender] == 1);  // the stranger's, for a claimed id
  inbox.forget_before(2);
  CHECK(inbox.rejections().total() == 1);
}

TEST_CASE("a claim from a writer the bus no longer knew holds nothing against the real host",
          "[transport][validation]") {
  const auto yard = test::corridor_yard();
  transport::MessageValidator v(yard);
  v.join(test_run(yard), 1);
  core::ParticipantStatus claim;
  claim.name = "vehicles 1-1";
  claim.role = core::ParticipantRole::vehicles;
  claim.first_vehicle = claim.last_vehicle = 1;
  CHECK(v.check(transport::Received<core::ParticipantStatus>{claim, transport::kUnknownSender}) == Verdict::reject);
  CHECK(v.counts()[Rejection::wrong_sender] == 1);
  CHECK(v.check(transport::Received<core::ParticipantStatus>{claim, 42}) == Verdict::accept);
}
