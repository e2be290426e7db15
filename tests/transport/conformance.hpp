#pragma once
// Shared pieces of the transport conformance suite: which backend, samples with every field
// set, and bounded receive loops.

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "yard/transport/registry.hpp"

namespace yard::test {

/// YARD_TRANSPORT (default inproc), YARD_DDS_DOMAIN, YARD_DDS_PROFILE_<name> for a profile.
struct Backend {
  std::string name;
  int domain = 0;
  std::string profile;
  std::shared_ptr<transport::InprocNetwork> network;  // inproc only: one per test
};
Backend backend_from_environment(const std::string& fallback_name = "inproc");
std::unique_ptr<transport::Bus> open(const Backend& backend);

core::RunConfig sample_run_config();
core::TickMessage sample_tick(core::Tick t);
core::Arrival sample_arrival(core::VehicleId v);
core::TaskCompletion sample_completion(core::VehicleId v);
core::InspectionFailure sample_failure(core::VehicleId v);
core::VehicleState sample_vehicle(core::VehicleId v, std::size_t path_length = 5);
core::StationStatus sample_station(core::StationId s);
core::ParticipantStatus sample_participant(std::uint32_t n);

/// True if `x` is among `xs`.
template <typename T>
bool contains(const std::vector<T>& xs, const T& x) {
  return std::find(xs.begin(), xs.end(), x) != xs.end();
}

/// Takes from `bus` into `out` until `done(out)` or `timeout`; true if done.
template <typename T>
bool receive_until(transport::Bus& bus, std::vector<T>& out, const std::function<bool(const std::vector<T>&)>& done,
                   std::chrono::milliseconds timeout = std::chrono::seconds(15)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    bus.take(out);
    if (done(out)) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    bus.wait(std::chrono::milliseconds(20));
  }
}

/// Publishes probes of every event topic from `from` until `to` has received one of each, so
/// that volatile topics are matched before a test sends what it checks. Drains both sides.
bool match_event_topics(transport::Bus& from, transport::Bus& to);

/// Takes what `bus` received until `states` holds `count` states and `reports` one, asking for
/// the reports first or last; false after 15 s.
bool take_tick(transport::Bus& bus, bool reports_first, std::size_t count,
               std::vector<transport::Received<core::VehicleState>>& states,
               std::vector<transport::Received<core::ParticipantStatus>>& reports);

/// Publishes `vehicles` for transport::kTicksAfterRetiring ticks from `first_tick`, a tick
/// every 2 ms (time for a writer created on the way to be discovered), taking what `readers`
/// received.
void keep_publishing(transport::Bus& bus, const std::vector<core::VehicleId>& vehicles, core::Tick first_tick,
                     const std::vector<transport::Bus*>& readers);

}  // namespace yard::test
