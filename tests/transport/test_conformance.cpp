// Transport conformance: the same cases for every backend (YARD_TRANSPORT=inproc|cyclonedds|
// fastdds), registered once per backend by tests/CMakeLists.txt and run in a private network
// namespace. Mixed-vendor cases are tagged [mixed] and need both DDS backends.
#include <catch2/catch.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <thread>

#include "conformance.hpp"
#include "yard/transport/bounds.hpp"

extern char** environ;

using namespace yard;
using test::contains;
using test::receive_until;

namespace {

/// Sends one sample of every topic from `a` and checks `b` gets each, every field equal.
void exchange_every_topic(transport::Bus& a, transport::Bus& b, core::VehicleId base) {
  REQUIRE(test::match_event_topics(a, b));
  auto config = test::sample_run_config();
  config.run_id += base;
  const auto tick = test::sample_tick(static_cast<core::Tick>(base));
  const auto arrival = test::sample_arrival(base + 1);
  const auto completion = test::sample_completion(base + 2);
  const auto failure = test::sample_failure(base + 3);
  const auto vehicle = test::sample_vehicle(base + 4);
  const auto station = test::sample_station(static_cast<core::StationId>(base % 1000 + 5));
  const auto participant = test::sample_participant(base + 6);
  a.publish(config);
  a.publish(tick);
  a.publish(arrival);
  a.publish(completion);
  a.publish(failure);
  a.publish(vehicle);
  a.publish(station);
  a.publish(participant);
  a.flush();
  std::vector<core::RunConfig> configs;
  std::vector<core::TickMessage> ticks;
  std::vector<core::Arrival> arrivals;
  std::vector<core::TaskCompletion> completions;
  std::vector<core::InspectionFailure> failures;
  std::vector<core::VehicleState> vehicles;
  std::vector<core::StationStatus> stations;
  std::vector<core::ParticipantStatus> participants;
  CHECK(receive_until<core::RunConfig>(b, configs, [&](const auto& xs) { return contains(xs, config); }));
  CHECK(receive_until<core::TickMessage>(b, ticks, [&](const auto& xs) { return contains(xs, tick); }));
  CHECK(receive_until<core::Arrival>(b, arrivals, [&](const auto& xs) { return contains(xs, arrival); }));
  CHECK(receive_until<core::TaskCompletion>(b, completions, [&](const auto& xs) { return contains(xs, completion); }));
  CHECK(receive_until<core::InspectionFailure>(b, failures, [&](const auto& xs) { return contains(xs, failure); }));
  CHECK(receive_until<core::VehicleState>(b, vehicles, [&](const auto& xs) { return contains(xs, vehicle); }));
  CHECK(receive_until<core::StationStatus>(b, stations, [&](const auto& xs) { return contains(xs, station); }));
  CHECK(receive_until<core::ParticipantStatus>(b, participants,
                                               [&](const auto& xs) { return contains(xs, participant); }));
}

}  // namespace

TEST_CASE("every topic and every field arrive intact, both ways", "[transport]") {
  const auto backend = test::backend_from_environment();
  INFO("transport " << backend.name);
  auto a = test::open(backend);
  auto b = test::open(backend);
  CHECK(a->transport() == backend.name);
  CHECK_FALSE(a->describe().empty());
  exchange_every_topic(*a, *b, 100);
  exchange_every_topic(*b, *a, 200);
}

TEST_CASE("what a participant wrote before it settled reaches a reader after it left", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  REQUIRE(test::match_event_topics(*a, *b));
  constexpr core::Tick kTicks = 40;  // within the event topics' history (64): b reads only at the end
  for (core::Tick t = 0; t < kTicks; ++t) a->publish(test::sample_tick(t));
  CHECK(a->settle(std::chrono::seconds(10)));
  a.reset();  // the writer's participant is gone; the reader must not need it any more
  std::vector<core::TickMessage> ticks;
  std::set<core::Tick> seen;
  CHECK(receive_until<core::TickMessage>(*b, ticks, [&](const auto& xs) {
    for (const auto& t : xs) seen.insert(t.tick);
    return seen.size() == static_cast<std::size_t>(kTicks);
  }));
  CHECK(seen.size() == static_cast<std::size_t>(kTicks));
}

TEST_CASE("readers opened again get what is written after, and the transient-local state again", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  const auto config = test::sample_run_config();
  a->publish(config);
  std::vector<core::RunConfig> configs;
  REQUIRE(receive_until<core::RunConfig>(*b, configs, [&](const auto& xs) { return contains(xs, config); }));
  if (backend.name == "inproc") {
    CHECK_FALSE(b->renew_readers());  // nothing ever stalls in memory
    return;
  }
  REQUIRE(b->renew_readers());
  configs.clear();
  CHECK(receive_until<core::RunConfig>(*b, configs, [&](const auto& xs) { return contains(xs, config); }));
  REQUIRE(test::match_event_topics(*a, *b));
  const auto tick = test::sample_tick(7);
  a->publish(tick);
  std::vector<core::TickMessage> ticks;
  CHECK(receive_until<core::TickMessage>(*b, ticks, [&](const auto& xs) { return contains(xs, tick); }));
  exchange_every_topic(*b, *a, 300);  // its writers stayed
}

TEST_CASE("keyed instances: hundreds of vehicles, none dropped", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  constexpr core::VehicleId kVehicles = 500;
  for (core::VehicleId v = 0; v < kVehicles; ++v) a->publish(test::sample_vehicle(v, 3));
  a->flush();
  std::vector<core::VehicleState> got;
  std::set<core::VehicleId> seen;
  const bool all = receive_until<core::VehicleState>(*b, got, [&](const auto& xs) {
    for (const auto& s : xs) seen.insert(s.vehicle);
    return seen.size() == kVehicles;
  });
  CHECK(all);
  CHECK(seen.size() == kVehicles);
}

TEST_CASE("a late joiner gets the transient-local state", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  const auto config = test::sample_run_config();
  a->publish(config);
  for (core::VehicleId v = 0; v < 20; ++v) a->publish(test::sample_vehicle(v));
  for (core::StationId s = 0; s < 3; ++s) a->publish(test::sample_station(s));
  a->flush();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto late = test::open(backend);
  std::vector<core::RunConfig> configs;
  std::vector<core::VehicleState> vehicles;
  std::vector<core::StationStatus> stations;
  CHECK(receive_until<core::RunConfig>(*late, configs, [&](const auto& xs) { return contains(xs, config); }));
  CHECK(receive_until<core::VehicleState>(*late, vehicles, [](const auto& xs) {
    std::set<core::VehicleId> ids;
    for (const auto& s : xs) ids.insert(s.vehicle);
    return ids.size() == 20;
  }));
  CHECK(receive_until<core::StationStatus>(*late, stations, [](const auto& xs) { return xs.size() >= 3; }));
}

TEST_CASE("a decided tick's status leaves with the tick's states and arrives beside them", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  REQUIRE(test::match_event_topics(*a, *b));
  for (const core::Tick t : {5, 6}) {
    INFO("tick " << t);
    std::vector<core::VehicleState> sent;
    for (core::VehicleId v = 0; v < 3; ++v) {
      sent.push_back(test::sample_vehicle(v));
      sent.back().tick = t;
      a->publish(sent.back());
    }
    auto report = test::sample_participant(static_cast<std::uint32_t>(t));
    report.tick = t;
    a->publish(report);  // no flush: the report sends what is held back
    std::vector<transport::Received<core::VehicleState>> states;
    std::vector<transport::Received<core::ParticipantStatus>> reports;
    REQUIRE(test::take_tick(*b, t == 5, sent.size(), states, reports));
    REQUIRE(reports.size() == 1);
    CHECK(reports.front().sample == report);
    CHECK(reports.front().sender != 0);
    REQUIRE(states.size() == sent.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
      CHECK(states[i].sample == sent[i]);
      CHECK(states[i].sender == reports.front().sender);
    }
  }
}

TEST_CASE("a retired vehicle's states are not handed to a late joiner", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto early = test::open(backend);
  for (core::VehicleId v = 0; v < 10; ++v) a->publish(test::sample_vehicle(v));
  a->flush();
  std::vector<core::VehicleState> seen_early;
  auto ids_of = [](const std::vector<core::VehicleState>& xs) {
    std::set<core::VehicleId> ids;
    for (const auto& s : xs) ids.insert(s.vehicle);
    return ids;
  };
  REQUIRE(
      receive_until<core::VehicleState>(*early, seen_early, [&](const auto& xs) { return ids_of(xs).size() == 10; }));
  for (core::VehicleId v = 0; v < 5; ++v) a->retire_vehicle(v);
  // The yard moves on: the batches that held a retired vehicle leave each writer's history
  // as newer ones come.
  test::keep_publishing(*a, {5, 6, 7, 8, 9}, 5001, {early.get()});
  auto late = test::open(backend);
  std::vector<core::VehicleState> seen_late;
  CHECK(receive_until<core::VehicleState>(*late, seen_late, [&](const auto& xs) {
    const auto ids = ids_of(xs);
    return ids.size() >= 5 && ids.count(9) != 0U;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  late->take(seen_late);
  const auto ids = ids_of(seen_late);
  CHECK(ids == std::set<core::VehicleId>{5, 6, 7, 8, 9});
}

// A long run leaves a writer with a long history behind its newest samples: a late joiner must
// still get every vehicle's newest state, nothing from long ago, and all of it from the one
// participant.
TEST_CASE("a late joiner gets the newest state of a vehicle written for 1,000 ticks", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto early = test::open(backend);
  constexpr core::Tick kTicks = 1000;
  std::vector<core::VehicleState> ignored;
  for (core::Tick t = 0; t < kTicks; ++t) {
    for (core::VehicleId v = 1; v <= 2; ++v) {
      auto s = test::sample_vehicle(v);
      s.tick = t;
      a->publish(s);
    }
    a->flush();
    a->take(ignored);
    early->take(ignored);
    // About a second in all, as a run writes them: heartbeats and acknowledgements come between.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  auto late = test::open(backend);
  std::vector<transport::Received<core::VehicleState>> seen;
  auto ticks_of = [&seen](core::VehicleId v) {
    std::set<core::Tick> ticks;
    for (const auto& r : seen) {
      if (r.sample.vehicle == v) ticks.insert(r.sample.tick);
    }
    return ticks;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  auto complete = [&] { return ticks_of(1).count(kTicks - 1) != 0U && ticks_of(2).count(kTicks - 1) != 0U; };
  while (!complete() && std::chrono::steady_clock::now() < deadline) {
    late->wait(std::chrono::milliseconds(20));
    late->receive(seen);
    a->take(ignored);
  }
  CHECK(complete());
  // What else comes with it (the backend's history for late joiners) is in by now.
  late->wait(std::chrono::milliseconds(200));
  late->receive(seen);
  for (core::VehicleId v = 1; v <= 2; ++v) {
    const auto ticks = ticks_of(v);
    REQUIRE_FALSE(ticks.empty());
    INFO("vehicle " << v << ": oldest tick " << *ticks.begin());
    CHECK(*ticks.begin() >= kTicks / 2);
  }
  std::set<transport::SenderId> senders;
  for (const auto& r : seen) senders.insert(r.sender);
  CHECK(senders.size() == 1);
}

TEST_CASE("samples of one writer arrive in the order written", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  REQUIRE(test::match_event_topics(*a, *b));
  constexpr int kTicks = 60;  // within the event topics' keep-last depth
  for (int t = 0; t < kTicks; ++t) a->publish(test::sample_tick(t));
  std::vector<core::TickMessage> got;
  CHECK(receive_until<core::TickMessage>(*b, got, [](const auto& xs) { return xs.size() >= kTicks; }));
  REQUIRE(got.size() == static_cast<std::size_t>(kTicks));
  for (int t = 0; t < kTicks; ++t) CHECK(got[static_cast<std::size_t>(t)].tick == t);
}

TEST_CASE("a path at its bound goes through, one over it is refused", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  const auto at_bound = test::sample_vehicle(7, core::kMaxPathLength);
  a->publish(at_bound);
  a->flush();
  std::vector<core::VehicleState> got;
  CHECK(receive_until<core::VehicleState>(*b, got, [&](const auto& xs) { return contains(xs, at_bound); }));
  CHECK_THROWS_AS(a->publish(test::sample_vehicle(8, core::kMaxPathLength + 1)), transport::BoundsError);
  auto too_full = test::sample_station(1);
  too_full.occupants.resize(transport::kMaxOccupants + 1);
  CHECK_THROWS_AS(a->publish(too_full), transport::BoundsError);
}

TEST_CASE("three participants in one process all see each other", "[transport]") {
  const auto backend = test::backend_from_environment();
  std::vector<std::unique_ptr<transport::Bus>> buses;
  for (int i = 0; i < 3; ++i) buses.push_back(test::open(backend));
  for (core::VehicleId i = 0; i < 3; ++i) {
    buses[i]->publish(test::sample_vehicle(1000 + i));
    buses[i]->flush();
  }
  for (auto& bus : buses) {
    std::vector<core::VehicleState> got;
    CHECK(receive_until<core::VehicleState>(*bus, got, [](const auto& xs) {
      std::set<core::VehicleId> ids;
      for (const auto& s : xs) ids.insert(s.vehicle);
      return ids.count(1000) + ids.count(1001) + ids.count(1002) == 3;
    }));
  }
  // Every participant counts itself and the other two, as reader and as writer, on every topic.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  auto all_matched = [&] {
    return std::all_of(buses.begin(), buses.end(),
                       [](const auto& bus) { return bus->matched_readers() == 3 && bus->matched_writers() == 3; });
  };
  while (!all_matched() && std::chrono::steady_clock::now() < deadline) {
    buses[0]->wait(std::chrono::milliseconds(20));
  }
  for (const auto& bus : buses) {
    CHECK(bus->matched_readers() == 3);
    CHECK(bus->matched_writers() == 3);
  }
}

TEST_CASE("participants come and go cleanly", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto steady = test::open(backend);
  for (int round = 0; round < 4; ++round) {
    auto transient = test::open(backend);
    transient->publish(test::sample_vehicle(static_cast<core::VehicleId>(2000 + round)));
    transient->flush();
    std::vector<core::VehicleState> got;
    CHECK(receive_until<core::VehicleState>(*steady, got, [&](const auto& xs) {
      return std::any_of(xs.begin(), xs.end(),
                         [&](const auto& s) { return s.vehicle == 2000U + static_cast<unsigned>(round); });
    }));
  }
}

namespace {

/// This binary started again as the peer of main.cpp (YARD_CONFORMANCE_PEER): another process
/// that publishes vehicle 4242 and reads everything until `stop` sends it station status 242.
class PeerProcess {
 public:
  PeerProcess() {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    REQUIRE(n > 0);
    self[n] = '\0';
    std::vector<std::string> env_strings{"YARD_CONFORMANCE_PEER=1"};
    for (char** e = environ; *e != nullptr; ++e) env_strings.emplace_back(*e);
    std::vector<char*> env;
    for (auto& s : env_strings) env.push_back(s.data());
    env.push_back(nullptr);
    char* argv[] = {self, nullptr};
    REQUIRE(posix_spawn(&child_, self, nullptr, nullptr, argv, env.data()) == 0);
  }
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;
  ~PeerProcess() {
    if (child_ == 0) return;
    kill(child_, SIGKILL);
    waitpid(child_, nullptr, 0);
  }

  /// Whether `backend` reaches another process at all; says so in the report when not.
  static bool possible(const test::Backend& backend) {
    if (transport::transport_features(backend.name).crosses_processes) return true;
    WARN(backend.name << " does not cross processes; nothing to check");
    return false;
  }

  /// Until `bus` has heard the peer (so that it is matched both ways).
  static bool heard_by(transport::Bus& bus) {
    std::vector<core::VehicleState> got;
    return receive_until<core::VehicleState>(bus, got, [](const auto& xs) {
      return std::any_of(xs.begin(), xs.end(), [](const auto& s) { return s.vehicle == 4242; });
    });
  }

  /// Signals the peer through `bus` and waits up to 30 s for it to exit 0.
  void stop(transport::Bus& bus) {
    bus.publish(test::sample_station(4242 % 1000));
    bus.flush();
    int status = -1;
    for (int i = 0; i < 300 && waitpid(child_, &status, WNOHANG) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (waitpid(child_, &status, WNOHANG) == 0) FAIL("the peer process did not stop within 30 s");
    child_ = 0;
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }

 private:
  pid_t child_ = 0;
};

}  // namespace

TEST_CASE("two processes exchange samples", "[transport]") {
  const auto backend = test::backend_from_environment();
  if (!PeerProcess::possible(backend)) return;
  auto bus = test::open(backend);
  PeerProcess peer;
  CHECK(PeerProcess::heard_by(*bus));
  peer.stop(*bus);
}

// Fast DDS 2.9 lost track of unregistrations that one acknowledgement from another process
// covered together: their samples stayed in the writer's history for good, or a later write
// spun forever (see FastBus::retire_vehicle, which therefore no longer unregisters).
TEST_CASE("vehicles retired many at a time, read in another process, leave no state behind", "[transport]") {
  const auto backend = test::backend_from_environment();
  if (!PeerProcess::possible(backend)) return;
  auto a = test::open(backend);
  PeerProcess peer;
  REQUIRE(PeerProcess::heard_by(*a));
  constexpr core::VehicleId kFirst = 100;
  constexpr core::VehicleId kPerRound = 20;
  constexpr core::VehicleId kRounds = 3;
  a->publish(test::sample_vehicle(7));  // never retired
  for (core::VehicleId round = 0; round < kRounds; ++round) {
    const core::VehicleId first = kFirst + round * kPerRound;
    for (core::Tick t = 0; t < 70; ++t) {  // more than the state topics' depth of 64
      for (core::VehicleId v = first; v < first + kPerRound; ++v) {
        auto s = test::sample_vehicle(v);
        s.tick = t;
        a->publish(s);
      }
      a->flush();
    }
    for (core::VehicleId v = first; v < first + kPerRound; ++v) a->retire_vehicle(v);
  }
  test::keep_publishing(*a, {7}, 70, {});
  auto idle = [&a](std::chrono::milliseconds how_long, transport::Bus* also) {
    std::vector<core::VehicleState> ignored;
    const auto deadline = std::chrono::steady_clock::now() + how_long;
    while (std::chrono::steady_clock::now() < deadline) {
      a->wait(std::chrono::milliseconds(20));
      a->take(ignored);
      if (also != nullptr) also->wait(std::chrono::milliseconds(1));
    }
  };
  idle(std::chrono::seconds(1), nullptr);
  auto late = test::open(backend);
  std::vector<core::VehicleState> seen;
  CHECK(receive_until<core::VehicleState>(*late, seen, [](const auto& xs) {
    return std::any_of(xs.begin(), xs.end(), [](const auto& s) { return s.vehicle == 7; });
  }));
  idle(std::chrono::seconds(1), late.get());
  late->take(seen);
  std::set<core::VehicleId> retired_seen;
  for (const auto& s : seen) {
    if (s.vehicle >= kFirst && s.vehicle < kFirst + kRounds * kPerRound) retired_seen.insert(s.vehicle);
  }
  CHECK(retired_seen.empty());
  peer.stop(*a);
}

TEST_CASE("Cyclone DDS and Fast DDS exchange every topic, both ways", "[mixed]") {
  auto cyclone_backend = test::backend_from_environment("cyclonedds");
  cyclone_backend.name = "cyclonedds";
  auto fast_backend = cyclone_backend;
  fast_backend.name = "fastdds";
  if (const char* p = std::getenv("YARD_DDS_PROFILE_cyclonedds")) cyclone_backend.profile = p;
  if (const char* p = std::getenv("YARD_DDS_PROFILE_fastdds")) fast_backend.profile = p;
  auto cyclone = test::open(cyclone_backend);
  auto fast = test::open(fast_backend);
  exchange_every_topic(*cyclone, *fast, 300);
  exchange_every_topic(*fast, *cyclone, 400);
}
