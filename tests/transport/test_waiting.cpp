// Transport conformance, the waits: which samples end Bus::wait_for_world. Registered with the
// rest of the suite once per backend (tests/CMakeLists.txt).
#include <catch2/catch.hpp>

#include <chrono>

#include "conformance.hpp"

using namespace yard;
using test::contains;
using test::receive_until;

TEST_CASE("waiting for the world, a participant wakes for a Tick and not for a peer's states", "[transport]") {
  const auto backend = test::backend_from_environment();
  auto a = test::open(backend);
  auto b = test::open(backend);
  REQUIRE(test::match_event_topics(*a, *b));
  a->publish(test::sample_vehicle(3));
  a->flush();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  bool waiting = false;
  while (!waiting && std::chrono::steady_clock::now() < deadline) waiting = b->wait(std::chrono::milliseconds(50));
  REQUIRE(waiting);  // the state is on b's bus, not taken
  CHECK_FALSE(b->wait_for_world(std::chrono::milliseconds(300)));
  std::vector<transport::Received<core::VehicleState>> states;
  b->receive(states);
  REQUIRE(states.size() == 1);
  CHECK(states.front().sample == test::sample_vehicle(3));

  const auto tick = test::sample_tick(12);
  a->publish(tick);
  bool woken = false;
  while (!woken && std::chrono::steady_clock::now() < deadline)
    woken = b->wait_for_world(std::chrono::milliseconds(50));
  CHECK(woken);
  std::vector<core::TickMessage> ticks;
  CHECK(receive_until<core::TickMessage>(*b, ticks, [&](const auto& xs) { return contains(xs, tick); }));
}
