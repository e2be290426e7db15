// Catch2 main of the conformance suite. With YARD_CONFORMANCE_PEER=1 the binary is instead
// the peer process of the two-process case: it publishes vehicle 4242 until it receives
// station status 242, then exits 0 (or 1 after 120 s: a bound for a hung test, not a
// budget; a Fast DDS case that retires 60 vehicles spends seconds waiting for acknowledgements).
#include <cstdlib>

#include "catch_session.hpp"
#include "conformance.hpp"

namespace {

int run_peer() {
  const auto backend = yard::test::backend_from_environment();
  auto bus = yard::test::open(backend);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::vector<yard::core::StationStatus> got;
  while (std::chrono::steady_clock::now() < deadline) {
    bus->publish(yard::test::sample_vehicle(4242));
    bus->wait(std::chrono::milliseconds(100));
    bus->take(got);
    for (const auto& s : got) {
      if (s.station == 242) return 0;
    }
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (std::getenv("YARD_CONFORMANCE_PEER") != nullptr) return run_peer();
  return yard::test::run_catch_session(argc, argv);
}
