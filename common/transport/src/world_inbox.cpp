#include "yard/transport/world_inbox.hpp"

#include "yard/transport/topics.hpp"

namespace yard::transport {

WorldInbox::WorldInbox(Bus& bus, const core::Yard& yard, const core::RunConfig& run, std::uint32_t expected_hosts)
    : bus_(bus), validator_(yard), expected_hosts_(expected_hosts) {
  validator_.join(run, 0);
}

void WorldInbox::poll(std::vector<core::VehicleState>& states, std::vector<core::StationStatus>* statuses) {
  std::vector<Received<core::VehicleState>> arrived;
  bus_.receive(arrived);
  {  // the world's own topics, and its own samples of them
    std::vector<core::RunConfig> a;
    std::vector<core::TickMessage> b;
    std::vector<core::Arrival> c;
    std::vector<core::TaskCompletion> d;
    std::vector<core::InspectionFailure> e;
    bus_.take(a);
    bus_.take(b);
    bus_.take(c);
    bus_.take(d);
    bus_.take(e);
  }
  for (auto& r : arrived) {
    const auto verdict = validator_.check(r, nullptr, false);
    if (verdict == Verdict::hold) {
      validator_.count(Rejection::wrong_sender, std::string(kTopic<core::VehicleState>.name) + " of vehicle " +
                                                    std::to_string(r.sample.vehicle) +
                                                    " from a participant that claimed no vehicles");
    }
    if (verdict == Verdict::accept) states.push_back(std::move(r.sample));
  }
  poll_hosts();
  std::vector<Received<core::StationStatus>> received;
  bus_.receive(received);
  if (statuses == nullptr) return;
  for (auto& r : received) {
    // Held: a host whose claim has not reached the world yet; its next status comes in time.
    if (validator_.check(r) == Verdict::accept) statuses->push_back(std::move(r.sample));
  }
}

void WorldInbox::poll_hosts() {
  std::vector<Received<core::ParticipantStatus>> received;
  bus_.receive(received);
  for (auto& r : received) {
    if (validator_.check(r) != Verdict::accept) continue;
    auto& known = hosts_[r.sample.name];
    if (r.sample.tick >= known.tick || known.name.empty()) known = r.sample;
  }
  // An open roster takes vehicle hosts all through the run; a claim on an id someone holds is
  // still refused.
  if (!validator_.run().open_roster && hosts_.size() >= expected_hosts_) validator_.close_roster();
}

std::size_t WorldInbox::hosts_done(core::Tick t) const {
  std::size_t done = 0;
  for (const auto& [name, p] : hosts_) done += p.tick >= t ? 1U : 0U;
  return done;
}

}  // namespace yard::transport
