#include <catch2/catch.hpp>

#include <sstream>

#include "../support/test_yards.hpp"
#include "yard/sim/run.hpp"

using namespace yard;

namespace {

std::string trace_of(const core::Yard& yard, core::PolicyKind policy, std::uint64_t seed, std::uint32_t demand,
                     std::optional<std::uint64_t> shuffle = std::nullopt, bool share = true) {
  sim::RunOptions options;
  options.world.policy = policy;
  options.world.seed = seed;
  options.world.demand = demand;
  options.shuffle_seed = shuffle;
  options.share_plans = share;
  std::ostringstream trace;
  options.trace = &trace;
  (void)sim::run_in_process(yard, options);
  return trace.str();
}

}  // namespace

TEST_CASE("the same seed gives a byte-identical trace", "[sim][determinism]") {
  const auto yard = test::preset("small");
  for (auto policy :
       {core::PolicyKind::isolated, core::PolicyKind::orchestrated, core::PolicyKind::orchestrated_metered}) {
    const auto a = trace_of(yard, policy, 11, 60);
    const auto b = trace_of(yard, policy, 11, 60);
    CHECK(a.size() > 10'000);
    CHECK(a == b);
    CHECK(a != trace_of(yard, policy, 12, 60));
  }
}

TEST_CASE("adaptive: the same seed gives the same trace, in any message order", "[sim][determinism][adaptive]") {
  const auto yard = test::preset("small");
  const auto ordered = trace_of(yard, core::PolicyKind::adaptive, 5, 100);
  CHECK(ordered.size() > 10'000);
  CHECK(ordered == trace_of(yard, core::PolicyKind::adaptive, 5, 100, 7));
  CHECK(ordered != trace_of(yard, core::PolicyKind::adaptive, 6, 100));
}

TEST_CASE("message arrival order never changes the trace", "[sim][determinism]") {
  const auto yard = test::preset("small");
  for (auto policy :
       {core::PolicyKind::isolated, core::PolicyKind::orchestrated, core::PolicyKind::orchestrated_metered}) {
    INFO(core::to_string(policy));
    const auto ordered = trace_of(yard, policy, 5, 80);
    CHECK(ordered == trace_of(yard, policy, 5, 80, 1));
    CHECK(ordered == trace_of(yard, policy, 5, 80, 99));
  }
}

TEST_CASE("agents computing the plan each on their own give the shared plan's trace", "[sim][determinism][slow]") {
  const auto yard = test::preset("small");
  for (auto policy : {core::PolicyKind::isolated, core::PolicyKind::orchestrated,
                      core::PolicyKind::orchestrated_metered, core::PolicyKind::adaptive}) {
    INFO(core::to_string(policy));
    CHECK(trace_of(yard, policy, 3, 40, std::nullopt, true) == trace_of(yard, policy, 3, 40, std::nullopt, false));
  }
}

TEST_CASE("both policies see the same arrivals for the same seed", "[sim][determinism]") {
  sim::WorldConfig a;
  a.seed = 8;
  a.demand = 100;
  sim::WorldConfig b = a;
  b.policy = core::PolicyKind::isolated;
  CHECK(sim::arrival_schedule(a) == sim::arrival_schedule(b));
  const auto schedule = sim::arrival_schedule(a);
  CHECK(schedule.size() > 70);
  CHECK(schedule.size() < 130);
  for (std::size_t i = 1; i < schedule.size(); ++i) CHECK(schedule[i - 1].tick <= schedule[i].tick);
  for (const auto& arrival : schedule) {
    CHECK(arrival.tick < core::kWindowTicks);
    CHECK(arrival.charge_need >= 0);
    CHECK(arrival.charge_need <= core::ticks_from_seconds(120 * 60));
    CHECK(arrival.trust_micro >= 0);
    CHECK(arrival.trust_micro <= 10'000'000);
  }
}
