#include "yard/transport/lockstep.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace yard::transport {

void LockstepInbox::poll() {
  std::vector<core::RunConfig> configs;
  bus_.take(configs);
  run_configs_.insert(run_configs_.end(), configs.begin(), configs.end());
  std::vector<core::TickMessage> ticks;
  bus_.take(ticks);
  for (auto& t : ticks) ticks_[t.tick] = t;
  std::vector<core::Arrival> arrivals;
  bus_.take(arrivals);
  for (auto& a : arrivals) arrivals_[a.tick][a.vehicle] = a;
  std::vector<core::TaskCompletion> completions;
  bus_.take(completions);
  for (auto& c : completions) completions_[c.tick][c.vehicle] = c;
  std::vector<core::InspectionFailure> failures;
  bus_.take(failures);
  for (auto& f : failures) failures_[f.tick][f.vehicle] = f;
  std::vector<core::VehicleState> states;
  bus_.take(states);
  for (auto& v : states) vehicles_[v.tick][v.vehicle] = std::move(v);
  std::vector<core::StationStatus> statuses;
  bus_.take(statuses);
  for (auto& s : statuses) stations_[s.tick][s.station] = std::move(s);
  // Hosts do not use other hosts' presence, but an untaken sample keeps every wait awake.
  std::vector<core::ParticipantStatus> presence;
  bus_.take(presence);
}

std::optional<core::TickMessage> LockstepInbox::tick(core::Tick k) const {
  auto it = ticks_.find(k);
  if (it == ticks_.end()) return std::nullopt;
  return it->second;
}

bool LockstepInbox::has_events_of(core::Tick k) const {
  const auto t = tick(k);
  if (!t) return false;
  auto count = [k](const auto& by_tick) {
    auto it = by_tick.find(k);
    return it == by_tick.end() ? std::size_t{0} : it->second.size();
  };
  return count(arrivals_) >= t->arrivals && count(completions_) >= t->completions && count(failures_) >= t->failures;
}

std::vector<core::VehicleState> LockstepInbox::vehicle_states(core::Tick t) const {
  std::vector<core::VehicleState> out;
  if (auto it = vehicles_.find(t); it != vehicles_.end()) {
    for (const auto& [id, v] : it->second) out.push_back(v);
  }
  return out;
}

std::vector<core::StationStatus> LockstepInbox::station_statuses(core::Tick t) const {
  std::vector<core::StationStatus> out;
  if (auto it = stations_.find(t); it != stations_.end()) {
    for (const auto& [id, s] : it->second) out.push_back(s);
  }
  return out;
}

std::size_t LockstepInbox::vehicle_state_count(core::Tick t) const {
  auto it = vehicles_.find(t);
  return it == vehicles_.end() ? 0 : it->second.size();
}

std::size_t LockstepInbox::station_status_count(core::Tick t) const {
  auto it = stations_.find(t);
  return it == stations_.end() ? 0 : it->second.size();
}

bool LockstepInbox::ready_for(core::Tick k, std::size_t stations) const {
  if (!has_events_of(k)) return false;
  const auto t = tick(k);
  if (t->final_tick || k == 0) return true;
  return vehicle_state_count(k - 1) >= t->vehicles_expected && station_status_count(k - 1) >= stations;
}

std::string LockstepInbox::missing_for(core::Tick k, std::size_t stations) const {
  const auto t = tick(k);
  if (!t) return "Tick " + std::to_string(k) + " itself";
  std::string missing;
  auto add = [&](const std::string& what, std::size_t have, std::size_t want) {
    if (have >= want) return;
    missing += (missing.empty() ? "" : "; ") + what + ": " + std::to_string(have) + " of " + std::to_string(want);
  };
  auto count = [k](const auto& by_tick) {
    auto it = by_tick.find(k);
    return it == by_tick.end() ? std::size_t{0} : it->second.size();
  };
  add("arrivals of tick " + std::to_string(k), count(arrivals_), t->arrivals);
  add("task completions of tick " + std::to_string(k), count(completions_), t->completions);
  add("inspection failures of tick " + std::to_string(k), count(failures_), t->failures);
  if (!t->final_tick && k > 0) {
    add("vehicle states of tick " + std::to_string(k - 1), vehicle_state_count(k - 1), t->vehicles_expected);
    add("station statuses of tick " + std::to_string(k - 1), station_status_count(k - 1), stations);
  }
  return missing;
}

core::Snapshot LockstepInbox::snapshot(const core::Yard& yard, core::Tick k) const {
  core::Snapshot s;
  s.tick = k;
  s.vehicles = vehicle_states(k - 1);
  s.stations = station_statuses(k - 1);
  auto events_of = [k](const auto& by_tick, auto& out) {
    if (auto it = by_tick.find(k); it != by_tick.end()) {
      for (const auto& [vehicle, event] : it->second) out.push_back(event);
    }
  };
  events_of(arrivals_, s.arrivals);
  events_of(completions_, s.completions);
  events_of(failures_, s.failures);
  core::canonicalize(s, yard);
  return s;
}

void LockstepInbox::forget_before(core::Tick k) {
  auto drop = [k](auto& by_tick) { by_tick.erase(by_tick.begin(), by_tick.lower_bound(k - 1)); };
  drop(ticks_);
  drop(arrivals_);
  drop(completions_);
  drop(failures_);
  drop(vehicles_);
  drop(stations_);
}

Presence::Presence(Bus& bus, core::ParticipantStatus status) : bus_(bus), status_(std::move(status)) {
  status_.tick = -1;
  refresh_matches();
  bus_.publish(status_);
}

bool Presence::refresh_matches() {
  const auto readers = static_cast<std::uint32_t>(std::min<std::size_t>(bus_.matched_readers(), UINT32_MAX));
  const auto writers = static_cast<std::uint32_t>(std::min<std::size_t>(bus_.matched_writers(), UINT32_MAX));
  const bool changed = readers != status_.matched_readers || writers != status_.matched_writers;
  status_.matched_readers = readers;
  status_.matched_writers = writers;
  return changed;
}

void Presence::report_discovery() {
  if (status_.tick < 0 && refresh_matches()) bus_.publish(status_);
}

void Presence::decided(core::Tick k, std::uint64_t run_id) {
  refresh_matches();
  status_.tick = k;
  status_.run_id = run_id;
  bus_.publish(status_);
}

core::RunConfig await_run_config(Bus& bus, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<core::RunConfig> configs;
  while (true) {
    bus.take(configs);
    if (!configs.empty()) return configs.back();
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("no RunConfig from yardsim on " + bus.transport() + " within " +
                               std::to_string(timeout.count() / 1000) + " s: is yardsim running on this domain?");
    }
    bus.wait(std::chrono::milliseconds(50));
  }
}

std::string run_mismatch(const core::RunConfig& run, const core::Yard& yard, std::optional<core::PolicyKind> policy,
                         std::optional<std::uint64_t> seed) {
  std::string diff;
  auto add = [&](const std::string& what) { diff += (diff.empty() ? "" : "; ") + what; };
  if (run.yard_hash != yard.hash() || run.yard_name != yard.name()) {
    add("yard: the run uses [" + run.yard_name + "] (hash " + std::to_string(run.yard_hash) + "), this process [" +
        yard.name() + "] (hash " + std::to_string(yard.hash()) + ")");
  }
  if (policy && *policy != run.policy) {
    add(std::string("policy: the run uses [") + core::to_string(run.policy) + "], this process [" +
        core::to_string(*policy) + "]");
  }
  if (seed && *seed != run.seed) {
    add("seed: the run uses " + std::to_string(run.seed) + ", this process " + std::to_string(*seed));
  }
  return diff;
}

}  // namespace yard::transport
