#include <catch2/catch.hpp>

#include "yard/core/priority.hpp"

using namespace yard::core;

TEST_CASE("priority score follows equation (1) in fixed point", "[core][priority]") {
  PriorityWeights w;
  VehicleState v;
  v.entry_tick = 0;

  SECTION("no charge left: b is capped at 60 per hour") {
    v.charge_remaining = 0;
    CHECK(priority_micro(v, 0, 0, w) == 60LL * 60 * 1'000'000);
  }
  SECTION("two hours of charging: b = 1/2") {
    v.charge_remaining = 3220;  // 3220 ticks x 2.236 s = 7199.92 s
    // 60 x 3.6e12 / 7'199'920 ms, rounded down
    CHECK(priority_micro(v, 0, 0, w) == 30'000'333);
  }
  SECTION("stations completed and trust add linearly") {
    v.charge_remaining = 3220;
    v.completed = 2;
    v.trust_micro = 5'000'000;
    CHECK(priority_micro(v, 0, 0, w) == 30'000'333 + 40'000'000 + 5'000'000);
  }
  SECTION("time beyond the mean circuit time counts 5 points a second") {
    v.charge_remaining = 3220;
    // 3000 ticks = 6'708'000 ms in the yard; the circuit is 6'600'000 ms of service plus
    // no travel: 108 s over, 540 points.
    CHECK(priority_micro(v, 3000, 0, w) == 30'000'333 + 540'000'000);
    // Travel time pushes the expected circuit out: 100 ticks = 223.6 s more, no overtime.
    CHECK(priority_micro(v, 3000, 100, w) == 30'000'333);
  }
  SECTION("weights are configurable") {
    PriorityWeights only_trust{0, 0, 0, 3};
    v.trust_micro = 2'500'000;
    CHECK(priority_micro(v, 0, 0, only_trust) == 7'500'000);
  }
}

TEST_CASE("equal scores are ordered by vehicle id", "[core][priority]") {
  CHECK(higher_priority(10, 4, 10, 7));
  CHECK_FALSE(higher_priority(10, 7, 10, 4));
  CHECK(higher_priority(11, 9, 10, 1));
}
