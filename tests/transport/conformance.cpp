#include "conformance.hpp"

#include <cstdlib>
#include <thread>

#include "yard/transport/builtin.hpp"

namespace yard::test {

Backend backend_from_environment(const std::string& fallback_name) {
  transport::register_builtin_transports();
  Backend b;
  b.name = transport::transport_from_environment(fallback_name);
  b.domain = transport::domain_from_environment(0);
  std::string key = "YARD_DDS_PROFILE_" + b.name;
  if (const char* p = std::getenv(key.c_str())) b.profile = p;
  if (transport::transport_features(b.name).needs_network) b.network = transport::InprocNetwork::create();
  return b;
}

std::unique_ptr<transport::Bus> open(const Backend& backend) {
  transport::BusOptions options;
  options.domain_id = backend.domain;
  options.profile = backend.profile;
  options.network = backend.network;
  return transport::make_bus(backend.name, options);
}

core::RunConfig sample_run_config() {
  core::RunConfig c;
  c.run_id = 0x0123456789abcdefULL;
  c.yard_name = "medium";
  c.yard_hash = 0xfedcba9876543210ULL;
  c.seed = 424242;
  c.policy = core::PolicyKind::orchestrated_metered;
  c.demand = 225;
  c.window_ticks = 8050;
  c.vehicle_capacity = 260;
  c.paced = true;
  c.policy_hash = 0x5a5a0f0f3c3cc3c3ULL;
  c.model = core::Model::paper;
  c.open_roster = true;
  return c;
}

core::TickMessage sample_tick(core::Tick t) {
  // The paced-mode stale lists, with ids at both ends of their range.
  return core::TickMessage{t, 3, 2, 1, 177, t % 2 == 1, 0xfeedface12345678ULL, {0, 7, 4095}, {0, 5, 63}};
}

core::Arrival sample_arrival(core::VehicleId v) {
  return core::Arrival{v, 1234, 1610, 7'654'321, 0xfeedface12345679ULL};
}

core::TaskCompletion sample_completion(core::VehicleId v) {
  return core::TaskCompletion{v, 17, 4321, 0xfeedface1234567aULL};
}

core::InspectionFailure sample_failure(core::VehicleId v) {
  return core::InspectionFailure{v, 3, 4322, 0xfeedface1234567bULL};
}

core::VehicleState sample_vehicle(core::VehicleId v, std::size_t path_length) {
  core::VehicleState s;
  s.vehicle = v;
  s.tick = 5000;
  s.cell = core::Cell{12, 7};
  s.status = core::VehicleStatus::at_gate;
  s.station = 4;
  s.bay = 9;
  s.remaining = 0x0A;
  s.completed = 2;
  s.charge_remaining = 321;
  s.entry_tick = 4000;
  s.trust_micro = 9'999'999;
  s.status_since = 4990;
  s.task_done = true;
  s.failed_inspection = true;
  s.assignment = core::kToExit;
  s.entry_request = 4;
  s.request_since = 4989;
  s.tried_stations = 0x8000000000000005ULL;
  for (std::size_t i = 0; i < path_length; ++i) {
    s.path.push_back(i % 7 == 3 ? core::kOffRoad
                                : core::Cell{static_cast<std::int16_t>(i % 40), static_cast<std::int16_t>(i / 40)});
  }
  s.plan_blocked = true;
  s.priority_micro = -1'234'567'890'123LL;
  s.plan_hash = 0xdeadbeefcafef00dULL;
  s.run_id = 0xfeedface1234567cULL;
  return s;
}

core::StationStatus sample_station(core::StationId id) {
  core::StationStatus s;
  s.station = id;
  s.tick = 777;
  s.capacity = 30;
  for (core::VehicleId v = 0; v < 25; ++v) s.occupants.push_back({v * 3, static_cast<std::int16_t>(v)});
  s.admitted = {{900, 26}, {901, 27}};
  s.run_id = 0xfeedface1234567dULL;
  return s;
}

core::ParticipantStatus sample_participant(std::uint32_t n) {
  core::ParticipantStatus p;
  p.name = "vehicles " + std::to_string(n) + "-" + std::to_string(n + 99) + std::string(40, 'x');
  p.role = core::ParticipantRole::stations;
  p.first_vehicle = n;
  p.last_vehicle = 0xFFFFFFF0U - n;
  p.tick = -123456;
  p.run_id = 0xFEDCBA9876543210ULL + n;
  p.matched_readers = 0x7FFFFFFFU - n;
  p.matched_writers = 17;
  return p;
}

bool match_event_topics(transport::Bus& from, transport::Bus& to) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::vector<core::TickMessage> ticks;
  std::vector<core::Arrival> arrivals;
  std::vector<core::TaskCompletion> completions;
  std::vector<core::InspectionFailure> failures;
  constexpr core::VehicleId kProbe = 0xFFFFFF00;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ticks.empty()) from.publish(core::TickMessage{-1, 0, 0, 0, 0, false, 0, {}, {}});
    if (arrivals.empty()) from.publish(core::Arrival{kProbe, -1, 0, 0, 0});
    if (completions.empty()) from.publish(core::TaskCompletion{kProbe, 0, -1, 0});
    if (failures.empty()) from.publish(core::InspectionFailure{kProbe, 0, -1, 0});
    to.wait(std::chrono::milliseconds(50));
    to.take(ticks);
    to.take(arrivals);
    to.take(completions);
    to.take(failures);
    if (!ticks.empty() && !arrivals.empty() && !completions.empty() && !failures.empty()) {
      // Let probes still in flight arrive, then drop them on both sides.
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      for (transport::Bus* bus : {&from, &to}) {
        std::vector<core::TickMessage> a;
        std::vector<core::Arrival> b;
        std::vector<core::TaskCompletion> c;
        std::vector<core::InspectionFailure> d;
        bus->take(a);
        bus->take(b);
        bus->take(c);
        bus->take(d);
      }
      return true;
    }
  }
  return false;
}

bool take_tick(transport::Bus& bus, bool reports_first, std::size_t count,
               std::vector<transport::Received<core::VehicleState>>& states,
               std::vector<transport::Received<core::ParticipantStatus>>& reports) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (std::chrono::steady_clock::now() < deadline) {
    if (reports_first) bus.receive(reports);
    bus.receive(states);
    if (!reports_first) bus.receive(reports);
    if (states.size() >= count && !reports.empty()) return true;
    bus.wait(std::chrono::milliseconds(50));
  }
  return false;
}

void keep_publishing(transport::Bus& bus, const std::vector<core::VehicleId>& vehicles, core::Tick first_tick,
                     const std::vector<transport::Bus*>& readers) {
  std::vector<core::VehicleState> ignored;
  for (core::Tick t = first_tick; t < first_tick + transport::kTicksAfterRetiring; ++t) {
    for (const core::VehicleId v : vehicles) {
      auto s = sample_vehicle(v);
      s.tick = t;
      bus.publish(s);
    }
    bus.flush();
    bus.take(ignored);
    for (transport::Bus* reader : readers) reader->take(ignored);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace yard::test
