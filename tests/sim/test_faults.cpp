// Fault injection above the Bus: seeded, counted, and survived. Lockstep with resending
// must give exactly the fault-free trace whatever is dropped, duplicated, reordered or delayed.
#include <catch2/catch.hpp>

#include <sstream>

#include "../support/test_yards.hpp"
#include "yard/sim/run.hpp"
#include "yard/transport/fault_bus.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/registry.hpp"

using namespace yard;

namespace {

struct Outcome {
  std::string trace;
  sim::RunSummary summary;
};

Outcome run_with(const core::Yard& yard, core::PolicyKind policy, std::uint64_t seed, std::uint32_t demand,
                 const transport::FaultPlan& faults, core::Tick window_ticks = core::kWindowTicks) {
  sim::RunOptions options;
  options.world.policy = policy;
  options.world.seed = seed;
  options.world.demand = demand;
  options.world.window_ticks = window_ticks;
  options.bus.faults = faults;
  std::ostringstream trace;
  options.trace = &trace;
  Outcome out;
  out.summary = sim::run_in_process(yard, options);
  out.trace = trace.str();
  return out;
}

/// Sends `count` vehicle states from one participant and returns what the other received.
std::vector<core::VehicleState> received_through(const transport::FaultPlan& plan, int count,
                                                 transport::FaultCounts* counts = nullptr) {
  auto network = transport::InprocNetwork::create({});
  auto sender = network->join();
  auto receiver = transport::with_faults(network->join(), plan, "receiver");
  std::vector<core::VehicleState> got;
  for (int i = 0; i < count; ++i) {
    core::VehicleState s;
    s.vehicle = static_cast<core::VehicleId>(i);
    s.tick = 0;
    sender->publish(s);
    receiver->take(got);
  }
  for (int round = 0; round < 3; ++round) receiver->take(got);  // held-back samples
  if (counts != nullptr) *counts = transport::fault_counts(*receiver);
  return got;
}

}  // namespace

TEST_CASE("injected faults are drawn from the seed and counted", "[transport][faults]") {
  transport::FaultPlan plan;
  plan.drop = 0.2;
  plan.duplicate = 0.1;
  plan.reorder = 0.1;
  plan.seed = 42;
  transport::FaultCounts counts;
  const auto a = received_through(plan, 5000, &counts);
  const auto b = received_through(plan, 5000);
  CHECK(a == b);  // same seed, same label: the same samples dropped, doubled and moved
  plan.seed = 43;
  CHECK(a != received_through(plan, 5000));
  CHECK(counts.received == 5000);
  // Shares within a few standard deviations of the plan (binomial, n = 5000).
  CHECK(counts.dropped > 880);
  CHECK(counts.dropped < 1120);
  CHECK(counts.duplicated > 300);
  CHECK(counts.duplicated < 500);
  CHECK(counts.reordered > 280);
  CHECK(counts.reordered < 450);
  CHECK(a.size() == counts.received - counts.dropped + counts.duplicated);
  // Reordered samples really arrive after later ones.
  bool out_of_order = false;
  for (std::size_t i = 1; i < a.size(); ++i) out_of_order = out_of_order || a[i].vehicle < a[i - 1].vehicle;
  CHECK(out_of_order);
}

TEST_CASE("a delayed sample waits for the ticks it is delayed by", "[transport][faults]") {
  transport::FaultPlan plan;
  plan.delay_ticks = 2;
  plan.delay_share = 1.0 - 1e-9;
  auto network = transport::InprocNetwork::create({});
  auto sender = network->join();
  auto receiver = transport::with_faults(network->join(), plan, "receiver");
  core::VehicleState s;
  s.vehicle = 7;
  sender->publish(core::TickMessage{0, 0, 0, 0, 0, false, 0, {}, {}});
  std::vector<core::TickMessage> ticks;
  receiver->take(ticks);  // may itself be delayed: only the newest tick seen matters
  sender->publish(s);
  std::vector<core::VehicleState> got;
  receiver->take(got);
  CHECK(got.empty());
  for (core::Tick t = 1; t <= 4; ++t) {
    sender->publish(core::TickMessage{t, 0, 0, 0, 0, false, 0, {}, {}});
    receiver->take(ticks);
    receiver->take(got);
  }
  REQUIRE(got.size() == 1);
  CHECK(got[0].vehicle == 7);
}

TEST_CASE("a fault plan out of range is refused, naming the field", "[transport][faults]") {
  auto refused = [](transport::FaultPlan plan, const std::string& field) {
    try {
      transport::validate(plan);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(field) != std::string::npos;
    }
    return false;
  };
  transport::FaultPlan plan;
  CHECK_NOTHROW(transport::validate(plan));
  plan.drop = 1.0;
  CHECK(refused(plan, "drop"));
  plan.drop = -0.1;
  CHECK(refused(plan, "drop"));
  plan = {};
  plan.drop_by_topic["VehicleStat"] = 0.1;
  CHECK(refused(plan, "unknown topic [VehicleStat]"));
  plan = {};
  plan.duplicate = 1.5;
  CHECK(refused(plan, "duplicate"));
  plan = {};
  plan.delay_share = 0.2;
  CHECK(refused(plan, "delay share"));
  plan = {};
  plan.delay_ticks = -1;
  CHECK(refused(plan, "delay"));
  plan = {};
  plan.cut_stations_at = -2;
  CHECK(refused(plan, "cut stations at"));
}

TEST_CASE("a participant cut off from the stations host hears nothing of it, and the rest as before",
          "[transport][faults]") {
  transport::FaultPlan plan;
  plan.cut_stations_at = 3;
  auto network = transport::InprocNetwork::create({});
  auto sender = network->join();
  auto receiver = transport::with_faults(network->join(), plan, "world");
  std::vector<core::TickMessage> ticks;
  std::vector<core::StationStatus> statuses;
  std::vector<core::ParticipantStatus> reports;
  std::vector<core::VehicleState> states;
  auto tick_then_send = [&](core::Tick t) {
    sender->publish(core::TickMessage{t, 0, 0, 0, 0, false, 0, {}, {}});
    receiver->take(ticks);
    core::StationStatus station;
    station.tick = t;
    sender->publish(station);
    core::ParticipantStatus stations_host{"stations", core::ParticipantRole::stations, 0, 0, t, 0, 1, 1};
    core::ParticipantStatus vehicles_host{"vehicles 0-9", core::ParticipantRole::vehicles, 0, 9, t, 0, 1, 1};
    sender->publish(stations_host);
    sender->publish(vehicles_host);
    core::VehicleState v;
    v.tick = t;
    sender->publish(v);
    receiver->take(statuses);
    receiver->take(reports);
    receiver->take(states);
  };
  for (core::Tick t = 0; t < 3; ++t) tick_then_send(t);
  CHECK(statuses.size() == 3);
  CHECK(reports.size() == 6);
  (void)receiver->renew_readers();  // new readers do not end the cut
  for (core::Tick t = 3; t < 6; ++t) tick_then_send(t);
  CHECK(statuses.size() == 3);
  REQUIRE(reports.size() == 9);
  for (std::size_t i = 6; i < reports.size(); ++i) CHECK(reports[i].role == core::ParticipantRole::vehicles);
  CHECK(states.size() == 6);
  CHECK_FALSE(receiver->rejoin());  // an in-memory participant never rejoins, so the cut stays
  tick_then_send(6);
  CHECK(statuses.size() == 3);
  CHECK(transport::fault_counts(*receiver).dropped == 8);
}

TEST_CASE("under dropped, doubled, reordered and delayed messages the trace is the fault-free one", "[sim][faults]") {
  const auto yard = test::preset("small");
  // Each policy at one drop rate, to keep the sanitizer build short; deploy/chaos.sh has the
  // whole matrix.
  const std::pair<core::PolicyKind, double> cases[] = {{core::PolicyKind::isolated, 0.1},
                                                       {core::PolicyKind::orchestrated, 0.3},
                                                       {core::PolicyKind::orchestrated_metered, 0.1}};
  for (const auto& [policy, drop] : cases) {
    INFO(core::to_string(policy) << ", drop " << drop);
    const auto clean = run_with(yard, policy, 9, 60, {});
    CHECK(clean.summary.faults.received == 0);
    transport::FaultPlan plan;
    plan.drop = drop;
    plan.duplicate = 0.05;
    plan.reorder = 0.1;
    plan.delay_ticks = 2;
    plan.delay_share = 0.05;
    plan.seed = 17;
    const auto faulty = run_with(yard, policy, 9, 60, plan);
    CHECK(faulty.summary.faults.dropped > 1000);
    CHECK(faulty.summary.faults.duplicated > 100);
    CHECK(faulty.summary.stalled_ticks > 100);
    CHECK(faulty.summary.collisions == 0);
    CHECK(faulty.trace == clean.trace);
  }
}

TEST_CASE("one topic can be made lossy on its own", "[sim][faults]") {
  const auto yard = test::preset("small");
  const auto clean = run_with(yard, core::PolicyKind::orchestrated, 4, 60, {});
  transport::FaultPlan plan;
  plan.drop_by_topic["StationStatus"] = 0.5;
  const auto faulty = run_with(yard, core::PolicyKind::orchestrated, 4, 60, plan);
  CHECK(faulty.summary.faults.dropped > 1000);
  CHECK(faulty.trace == clean.trace);
}

TEST_CASE("a host that lost RunConfig or a claim still joins: loss at the start never stops a run", "[sim][faults]") {
  const auto yard = test::preset("small");
  // Short runs (a 20-minute window): what is at stake is the start, and every tick after it
  // stalls and resends while ParticipantStatus loses nine samples in ten.
  const auto short_run = [&](const transport::FaultPlan& plan) {
    return run_with(yard, core::PolicyKind::orchestrated, 7, 8, plan, core::ticks_from_seconds(20 * 60));
  };
  const auto clean = short_run({});
  REQUIRE(clean.summary.arrivals > 0);
  for (const char* topic : {"RunConfig", "ParticipantStatus"}) {
    for (std::uint64_t fault_seed = 1; fault_seed <= 3; ++fault_seed) {
      INFO(topic << " dropped at 90 %, fault seed " << fault_seed);
      transport::FaultPlan plan;
      plan.drop_by_topic[topic] = 0.9;
      plan.seed = fault_seed;
      const auto faulty = short_run(plan);
      CHECK(faulty.summary.faults.dropped > 0);
      CHECK(faulty.trace == clean.trace);
    }
  }
}
