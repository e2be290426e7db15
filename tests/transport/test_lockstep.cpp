// LockstepInbox over the in-memory bus: what a participant deciding tick k reads, whatever
// order and however many times its samples arrive; and when a participant waiting to join
// rejoins the domain (DiscoveryWatch), and when one stuck mid-run renews its readers
// (StallWatch).
#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "../support/vehicle_states.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/lockstep.hpp"

using namespace yard;
using yard::test::arrival;

namespace {

core::RunConfig run_of(const core::Yard& yard, std::uint64_t run_id) {
  core::RunConfig run;
  run.run_id = run_id;
  run.yard_name = yard.name();
  run.yard_hash = yard.hash();
  run.vehicle_capacity = 10;
  return run;
}

core::TickMessage tick_with(core::Tick k, std::uint32_t arrivals, std::uint64_t run_id) {
  core::TickMessage t;
  t.tick = k;
  t.arrivals = arrivals;
  t.run_id = run_id;
  return t;
}

core::ParticipantStatus claim(const std::string& name, core::VehicleId first, core::VehicleId last) {
  core::ParticipantStatus p;
  p.name = name;
  p.role = core::ParticipantRole::vehicles;
  p.first_vehicle = first;
  p.last_vehicle = last;
  p.tick = -1;
  return p;
}

struct Participants {
  core::Yard yard = test::corridor_yard();
  std::shared_ptr<transport::InprocNetwork> network = transport::InprocNetwork::create();
  std::unique_ptr<transport::Bus> world = network->join();
  std::unique_ptr<transport::Bus> host = network->join();
  transport::LockstepInbox inbox{*host, yard};
};

}  // namespace

TEST_CASE("a tick is ready only once its Tick and every event it announces are in, in any order",
          "[transport][lockstep]") {
  Participants p;
  p.world->publish(run_of(p.yard, 5));
  p.inbox.poll();
  REQUIRE(p.inbox.joined());
  CHECK(p.inbox.run().run_id == 5);

  p.host->publish(claim("vehicles 0-9", 0, 9));
  p.world->publish(tick_with(0, 2, 5));  // the Tick before its events
  p.world->publish(arrival(3, 0, 5));
  p.inbox.poll();
  CHECK_FALSE(p.inbox.has_events_of(0));
  CHECK_FALSE(p.inbox.ready_for(0, 0));
  CHECK_THAT(p.inbox.missing_for(0, 0), Catch::Contains("arrival"));

  p.world->publish(arrival(1, 0, 5));
  p.world->publish(arrival(1, 0, 5));  // sent again after a stall: counts once
  p.inbox.poll();
  CHECK(p.inbox.ready_for(0, 0));
  CHECK(p.inbox.missing_for(0, 0).empty());
  const core::Snapshot s = p.inbox.snapshot(p.yard, 0);
  REQUIRE(s.arrivals.size() == 2);
  CHECK(s.arrivals[0].vehicle == 1);  // canonical order, not arrival order
  CHECK(s.arrivals[1].vehicle == 3);
  CHECK(s.stations.size() == p.yard.stations().size());
}

TEST_CASE("samples of another run, and events from anyone but the world, never reach a snapshot",
          "[transport][lockstep]") {
  Participants p;
  auto stranger = p.network->join();
  p.world->publish(run_of(p.yard, 5));
  p.host->publish(claim("vehicles 0-9", 0, 9));
  p.inbox.poll();
  p.world->publish(tick_with(0, 1, 5));
  p.world->publish(arrival(2, 0, 6));    // another run
  stranger->publish(arrival(4, 0, 5));   // not the world
  stranger->publish(run_of(p.yard, 6));  // another RunConfig
  p.inbox.poll();
  CHECK_FALSE(p.inbox.ready_for(0, 0));
  CHECK(p.inbox.rejections()[transport::Rejection::wrong_run] == 2);
  CHECK(p.inbox.rejections()[transport::Rejection::wrong_sender] == 1);
  p.world->publish(arrival(2, 0, 5));
  p.inbox.poll();
  REQUIRE(p.inbox.ready_for(0, 0));
  const core::Snapshot s = p.inbox.snapshot(p.yard, 0);
  REQUIRE(s.arrivals.size() == 1);
  CHECK(s.arrivals[0].vehicle == 2);
}

TEST_CASE("forgetting a decided tick keeps only what the next one needs", "[transport][lockstep]") {
  Participants p;
  p.world->publish(run_of(p.yard, 5));
  for (core::Tick k = 0; k < 3; ++k) p.world->publish(tick_with(k, 0, 5));
  p.inbox.poll();
  CHECK(p.inbox.tick(0).has_value());
  p.inbox.forget_before(2);
  CHECK_FALSE(p.inbox.tick(0).has_value());
  CHECK(p.inbox.tick(2).has_value());
}

TEST_CASE("the run starts only once every vehicle id is claimed, and a later claim finds it taken",
          "[transport][lockstep]") {
  Participants p;
  auto other_host = p.network->join();
  auto intruder = p.network->join();
  p.world->publish(run_of(p.yard, 5));
  p.world->publish(tick_with(0, 0, 5));
  p.host->publish(claim("vehicles 0-4", 0, 4));
  p.inbox.poll();
  CHECK_FALSE(p.inbox.ready_for(0, 0));
  CHECK_THAT(p.inbox.missing_for(0, 0), Catch::Contains("a claim on vehicles 5-9"));
  CHECK_THAT(p.inbox.missing_for(0, 3), Catch::Contains("a stations host"));
  other_host->publish(claim("vehicles 5-9", 5, 9));
  p.inbox.poll();
  CHECK(p.inbox.ready_for(0, 0));
  CHECK(p.inbox.unclaimed(false).empty());
  intruder->publish(claim("vehicles 0-9", 0, 9));  // joins the live run: every id is taken
  p.inbox.poll();
  CHECK(p.inbox.rejections()[transport::Rejection::conflicting_claim] == 1);
}

TEST_CASE("with an open roster the run starts without vehicle claims, and a newcomer claims a free id",
          "[transport][lockstep]") {
  Participants p;
  auto newcomer = p.network->join();
  auto intruder = p.network->join();
  core::RunConfig run = run_of(p.yard, 5);
  run.open_roster = true;
  p.world->publish(run);
  p.world->publish(tick_with(0, 0, 5));
  p.host->publish(claim("vehicles 5-9", 5, 9));
  p.inbox.poll();
  CHECK(p.inbox.ready_for(0, 0));
  CHECK_THAT(p.inbox.missing_for(0, 3), Catch::Contains("a stations host"));
  CHECK_THAT(p.inbox.missing_for(0, 3), !Catch::Contains("vehicles"));
  newcomer->publish(claim("vehicles 3-3", 3, 3));  // joins the live run: id 3 is free
  intruder->publish(claim("vehicles 4-6", 4, 6));  // 5 and 6 are held
  p.inbox.poll();
  CHECK(p.inbox.rejections()[transport::Rejection::conflicting_claim] == 1);
  CHECK(p.inbox.rejections().total() == 1);
}

TEST_CASE("with an open roster a newcomer takes states of ticks it has not seen opened", "[transport][lockstep]") {
  Participants p;
  core::RunConfig run = run_of(p.yard, 5);
  run.open_roster = true;
  p.world->publish(run);
  p.host->publish(claim("vehicles 0-9", 0, 9));
  p.world->publish(tick_with(40, 0, 5));  // the first Tick it hears, resent while others went on
  p.inbox.poll();
  core::VehicleState later;
  later.vehicle = 2;
  later.tick = 43;  // from the writer's history, before Ticks 41-43 reach it
  later.run_id = 5;
  later.entry_tick = later.status_since = later.request_since = 40;
  p.host->publish(later);
  p.inbox.poll();
  CHECK(p.inbox.rejections()[transport::Rejection::from_the_future] == 0);
  CHECK(p.inbox.vehicle_state_count(43) == 1);
}

namespace {

/// A participant whose matches the test sets, counting its rejoins; it sends and hears nothing.
class LonelyBus final : public transport::Bus {
 public:
  std::size_t readers = 1;  ///< its own reader only
  std::size_t writers = 0;
  bool can_rejoin = true;
  int rejoined = 0;
  int renewed = 0;
  std::vector<core::ParticipantStatus> statuses;  ///< every ParticipantStatus published

  void publish(const core::RunConfig&) override {}
  void publish(const core::TickMessage&) override {}
  void publish(const core::Arrival&) override {}
  void publish(const core::TaskCompletion&) override {}
  void publish(const core::InspectionFailure&) override {}
  void publish(const core::VehicleState&) override {}
  void publish(const core::StationStatus&) override {}
  void publish(const core::ParticipantStatus& s) override { statuses.push_back(s); }
  void retire_vehicle(core::VehicleId) override {}
  void receive(std::vector<transport::Received<core::RunConfig>>&) override {}
  void receive(std::vector<transport::Received<core::TickMessage>>&) override {}
  void receive(std::vector<transport::Received<core::Arrival>>&) override {}
  void receive(std::vector<transport::Received<core::TaskCompletion>>&) override {}
  void receive(std::vector<transport::Received<core::InspectionFailure>>&) override {}
  void receive(std::vector<transport::Received<core::VehicleState>>&) override {}
  void receive(std::vector<transport::Received<core::StationStatus>>&) override {}
  void receive(std::vector<transport::Received<core::ParticipantStatus>>&) override {}
  [[nodiscard]] std::size_t matched_readers() const override { return readers; }
  [[nodiscard]] std::size_t matched_writers() const override { return writers; }
  bool wait(std::chrono::milliseconds) override { return false; }
  [[nodiscard]] std::string transport() const override { return "lonely"; }
  bool rejoin() override {
    if (can_rejoin) ++rejoined;
    return can_rejoin;
  }
  bool renew_readers() override {
    ++renewed;
    return true;
  }
};

constexpr std::chrono::seconds kLonely{10};
const auto t0 = transport::DiscoveryWatch::Clock::now();

}  // namespace

TEST_CASE("a participant nobody matched rejoins once it stayed alone that long, and again after as long",
          "[transport][lockstep]") {
  LonelyBus bus;
  transport::DiscoveryWatch watch(kLonely);
  CHECK_FALSE(watch.check(bus, 0, t0));  // alone from now on
  CHECK_FALSE(watch.check(bus, 0, t0 + kLonely - std::chrono::milliseconds(1)));
  CHECK(watch.check(bus, 0, t0 + kLonely));
  CHECK_FALSE(watch.check(bus, 0, t0 + kLonely + std::chrono::seconds(1)));  // the new participant's own time
  CHECK(watch.check(bus, 0, t0 + 2 * kLonely));
  CHECK(bus.rejoined == 2);
  CHECK(watch.rejoins() == 2);
}

TEST_CASE("a participant another one has matched, or whose backend never needs it, does not rejoin",
          "[transport][lockstep]") {
  LonelyBus heard;
  heard.readers = 2;  // another participant's reader matched its writers
  LonelyBus hearing;
  hearing.writers = 1;  // another participant's writer matched every reader of it
  LonelyBus plain;
  plain.can_rejoin = false;
  for (auto* bus : {&heard, &hearing, &plain}) {
    transport::DiscoveryWatch watch(kLonely);
    CHECK_FALSE(watch.check(*bus, 0, t0));
    CHECK_FALSE(watch.check(*bus, 0, t0 + 3 * kLonely));
    CHECK(watch.rejoins() == 0);
  }
  CHECK(heard.rejoined + hearing.rejoined == 0);
}

TEST_CASE("a participant matched for a while is alone again only from then on", "[transport][lockstep]") {
  LonelyBus bus;
  transport::DiscoveryWatch watch(kLonely);
  CHECK_FALSE(watch.check(bus, 0, t0));
  bus.readers = 2;
  CHECK_FALSE(watch.check(bus, 0, t0 + kLonely / 2));
  bus.readers = 1;  // the other one left: the wait starts over
  CHECK_FALSE(watch.check(bus, 0, t0 + kLonely));
  CHECK_FALSE(watch.check(bus, 0, t0 + 2 * kLonely - std::chrono::milliseconds(1)));
  CHECK(watch.check(bus, 0, t0 + 2 * kLonely));
  CHECK(bus.rejoined == 1);
}

TEST_CASE("a participant matched by fewer than another one reports rejoins; one as well matched does not",
          "[transport][lockstep]") {
  LonelyBus behind;
  behind.readers = 4;  // and 5 participants are there: one never matched it
  behind.writers = 1;
  transport::DiscoveryWatch watch(kLonely);
  CHECK_FALSE(watch.check(behind, 5, t0));
  CHECK_FALSE(watch.check(behind, 5, t0 + kLonely - std::chrono::milliseconds(1)));
  CHECK(watch.check(behind, 5, t0 + kLonely));
  CHECK(watch.note().find("more readers") != std::string::npos);
  behind.readers = 5;  // the new participant matched everyone
  CHECK_FALSE(watch.check(behind, 5, t0 + 3 * kLonely));
  CHECK_FALSE(watch.check(behind, 4, t0 + 5 * kLonely));  // a late reporter lagging behind it
  CHECK(behind.rejoined == 1);
}

TEST_CASE("a reader that keeps hearing less of the run than it announces rejoins; a moment short does not",
          "[transport][lockstep]") {
  LonelyBus monitor;  // reads only: no writers of its own, and matched by the run
  monitor.readers = 0;
  monitor.writers = 3;
  transport::DiscoveryWatch watch(kLonely);
  CHECK_FALSE(watch.check_heard(monitor, true, t0));
  CHECK_FALSE(watch.check_heard(monitor, false, t0 + kLonely / 2));  // the states came in after all
  CHECK_FALSE(watch.check_heard(monitor, true, t0 + kLonely));
  CHECK_FALSE(watch.check_heard(monitor, true, t0 + 2 * kLonely - std::chrono::milliseconds(1)));
  CHECK(watch.check_heard(monitor, true, t0 + 2 * kLonely));
  CHECK(watch.note().find("fell short of what the run announced") != std::string::npos);
  CHECK(monitor.rejoined == 1);
}

TEST_CASE("a joining host reports its discovery at most every quarter second, and its last change always",
          "[transport][lockstep]") {
  using std::chrono::milliseconds;
  LonelyBus bus;
  bus.writers = 1;
  core::ParticipantStatus status;
  status.name = "vehicles 0-9";
  transport::Presence presence(bus, status);
  const auto start = transport::Presence::Clock::now();  // not before its first report
  REQUIRE(bus.statuses.size() == 1);                     // on joining
  bus.readers = 2;
  presence.report_discovery(0, false, start + milliseconds(1));
  bus.readers = 3;
  presence.report_discovery(0, false, start + milliseconds(100));
  CHECK(bus.statuses.size() == 1);  // matches come one endpoint at a time: no report each
  presence.report_discovery(0, false, start + transport::Presence::kReportEvery);
  REQUIRE(bus.statuses.size() == 2);
  CHECK(bus.statuses.back().matched_readers == 3);  // the newest counts, though nothing changed since
  presence.report_discovery(0, false, start + 4 * transport::Presence::kReportEvery);
  CHECK(bus.statuses.size() == 2);  // nothing new to say
  bus.readers = 4;
  presence.report_discovery(0, false, start + 4 * transport::Presence::kReportEvery);
  REQUIRE(bus.statuses.size() == 3);  // long after the last report: at once
  CHECK(bus.statuses.back().matched_readers == 4);
}

TEST_CASE("a process refuses a run whose model or policy it does not define, or that differs from its own",
          "[transport][lockstep]") {
  const core::Yard yard = test::corridor_yard();
  core::RunConfig run = run_of(yard, 7);
  run.policy = core::PolicyKind::isolated;
  run.model = core::Model::paper;
  CHECK(transport::run_mismatch(run, yard, core::PolicyKind::isolated, std::nullopt).empty());
  CHECK_THAT(transport::run_mismatch(run, yard, core::PolicyKind::orchestrated, std::nullopt),
             Catch::Contains("policy: the run uses [isolated]"));
  run.policy = core::PolicyKind::adaptive;  // not one of the paper's policies
  CHECK_THAT(transport::run_mismatch(run, yard, std::nullopt, std::nullopt), Catch::Contains("does not define"));
  run.policy = core::PolicyKind::orchestrated;
  run.model = static_cast<core::Model>(9);  // from a newer build, or a forged sample
  CHECK_THAT(transport::run_mismatch(run, yard, std::nullopt, std::nullopt), Catch::Contains("model 9"));
}

TEST_CASE("a host is left behind once a peer decided a tick after the one it waits for, until that Tick comes",
          "[transport][lockstep]") {
  Participants p;
  std::unique_ptr<transport::Bus> peer = p.network->join();
  auto run = run_of(p.yard, 5);
  run.paced = true;  // only a paced run lets a peer get ahead
  p.world->publish(run);
  p.world->publish(tick_with(40, 0, 5));
  auto decided = claim("vehicles 0-4", 0, 4);
  decided.run_id = 5;
  decided.tick = 39;
  peer->publish(decided);
  p.inbox.poll();
  CHECK_FALSE(p.inbox.left_behind(40));  // the peer decided only what this host has seen opened
  decided.tick = 42;
  peer->publish(decided);
  p.inbox.poll();
  CHECK(p.inbox.left_behind(40));  // Tick 41 was sent: the peer decided 41 and 42
  CHECK(p.inbox.left_behind(41));
  CHECK_FALSE(p.inbox.left_behind(42));
  p.world->publish(tick_with(41, 0, 5));
  p.inbox.poll();
  CHECK_FALSE(p.inbox.left_behind(40));

  LonelyBus host;  // matched as well as anyone
  host.readers = 5;
  host.writers = 1;
  transport::DiscoveryWatch watch(kLonely);
  CHECK_FALSE(watch.check(host, 5, true, t0));
  CHECK_FALSE(watch.check(host, 5, false, t0 + kLonely / 2));  // Tick k+1 came after all
  CHECK_FALSE(watch.check(host, 5, true, t0 + kLonely));
  CHECK(watch.check(host, 5, true, t0 + 2 * kLonely));
  CHECK(watch.note().find("whose Tick never reached this one for 10 s: opened its readers again") != std::string::npos);
  CHECK(host.renewed == 1);
  CHECK(host.rejoined == 0);
}

TEST_CASE("a host is outrun once a peer decided the tick it waits for", "[transport][lockstep]") {
  Participants p;
  std::unique_ptr<transport::Bus> peer = p.network->join();
  p.world->publish(run_of(p.yard, 5));
  p.world->publish(tick_with(0, 0, 5));
  p.inbox.poll();
  CHECK_FALSE(p.inbox.outrun(0));  // nobody decided anything yet
  auto decided = claim("vehicles 0-4", 0, 4);
  decided.run_id = 5;
  decided.tick = 0;
  peer->publish(decided);
  p.inbox.poll();
  CHECK(p.inbox.outrun(0));  // the peer had everything tick 0 needs
  CHECK_FALSE(p.inbox.outrun(1));
}

TEST_CASE("a participant stuck on one tick while its peers are past it renews its readers, and again after as long",
          "[transport][lockstep]") {
  constexpr std::chrono::seconds kStuck{5};
  LonelyBus host;
  host.readers = 5;
  host.writers = 1;
  transport::StallWatch watch(kStuck);
  CHECK_FALSE(watch.check(host, 122, true, t0));
  CHECK_FALSE(watch.check(host, 122, true, t0 + kStuck - std::chrono::milliseconds(1)));
  CHECK(watch.check(host, 122, true, t0 + kStuck));
  CHECK(watch.note().find("tick 122 waited 5 s") != std::string::npos);
  CHECK(watch.note().find("opened its readers again (1 time)") != std::string::npos);
  CHECK_FALSE(watch.check(host, 122, true, t0 + kStuck + std::chrono::seconds(1)));  // the new readers' own time
  CHECK(watch.check(host, 122, true, t0 + 2 * kStuck));
  CHECK(host.renewed == 2);
  CHECK(watch.renewals() == 2);
  CHECK(host.rejoined == 0);
}

TEST_CASE("a watch told to rejoin joins the domain again after two renewals in vain", "[transport][lockstep]") {
  constexpr std::chrono::seconds kStuck{5};
  LonelyBus world;
  transport::StallWatch watch(kStuck, 2);
  CHECK_FALSE(watch.check(world, 0, true, t0));
  CHECK(watch.check(world, 0, true, t0 + kStuck));
  CHECK(watch.check(world, 0, true, t0 + 2 * kStuck));
  CHECK(world.renewed == 2);
  CHECK(world.rejoined == 0);
  CHECK_FALSE(watch.rejoined_last());
  SECTION("still stuck: it rejoins, and a stall on that tick or the next rejoins again at once") {
    CHECK(watch.check(world, 0, true, t0 + 3 * kStuck));
    CHECK(world.rejoined == 1);
    CHECK(world.renewed == 2);
    CHECK(watch.rejoined_last());
    CHECK(watch.rejoins() == 1);
    CHECK(watch.note().find("joined the domain again, its readers renewed in vain before (1 time)") !=
          std::string::npos);
    CHECK(watch.check(world, 0, true, t0 + 4 * kStuck));
    CHECK(watch.rejoined_last());
    CHECK(world.rejoined == 2);
    CHECK_FALSE(watch.check(world, 1, true, t0 + 4 * kStuck));
    CHECK(watch.check(world, 1, true, t0 + 5 * kStuck));
    CHECK(watch.rejoined_last());
    CHECK(world.rejoined == 3);
    CHECK(world.renewed == 2);
    SECTION("two ticks on, a stall renews twice first again") {
      CHECK_FALSE(watch.check(world, 3, true, t0 + 5 * kStuck));
      CHECK(watch.check(world, 3, true, t0 + 6 * kStuck));
      CHECK(watch.check(world, 3, true, t0 + 7 * kStuck));
      CHECK(world.renewed == 4);
      CHECK(watch.check(world, 3, true, t0 + 8 * kStuck));
      CHECK(world.rejoined == 4);
    }
  }
  SECTION("a tick that moves on starts the count over; a bus that cannot rejoin renews") {
    CHECK_FALSE(watch.check(world, 1, true, t0 + 2 * kStuck));
    CHECK(watch.check(world, 1, true, t0 + 3 * kStuck));
    CHECK(watch.check(world, 1, true, t0 + 4 * kStuck));
    CHECK(world.rejoined == 0);
    CHECK(world.renewed == 4);
    world.can_rejoin = false;
    CHECK(watch.check(world, 1, true, t0 + 5 * kStuck));
    CHECK(world.rejoined == 0);
    CHECK(world.renewed == 5);
    CHECK_FALSE(watch.rejoined_last());
  }
  SECTION("a watch made without it never rejoins") {
    LonelyBus host;
    transport::StallWatch renew_only(kStuck);
    CHECK_FALSE(renew_only.check(host, 7, true, t0));
    for (int i = 1; i <= 4; ++i) CHECK(renew_only.check(host, 7, true, t0 + i * kStuck));
    CHECK(host.rejoined == 0);
    CHECK(host.renewed == 4);
  }
}

TEST_CASE("a tick that is slow but moves on, or that nobody has got past, renews nothing", "[transport][lockstep]") {
  constexpr std::chrono::seconds kStuck{5};
  LonelyBus host;
  transport::StallWatch watch(kStuck);
  // Every tick waits a while after a peer decided it, but each comes in time.
  for (core::Tick k = 0; k < 10; ++k) CHECK_FALSE(watch.check(host, k, true, t0 + k * (kStuck / 2)));
  // Nobody has decided the tick: what it lacks has not been sent yet.
  CHECK_FALSE(watch.check(host, 10, false, t0));
  CHECK_FALSE(watch.check(host, 10, false, t0 + 3 * kStuck));
  // Outrun only from now on: the wait starts here.
  CHECK_FALSE(watch.check(host, 10, true, t0 + 3 * kStuck));
  CHECK_FALSE(watch.check(host, 10, true, t0 + 4 * kStuck - std::chrono::milliseconds(1)));
  CHECK(watch.check(host, 10, true, t0 + 4 * kStuck));
  CHECK(host.renewed == 1);
}
