// LockstepInbox over the in-memory bus: what a participant deciding tick k reads, whatever
// order and however many times its samples arrive.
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
