// World's view of the other participants: which hosts joined and how far each has got (the
// roster itself is its WorldInbox's), whose states are missing, and the vehicles it stops
// and holds for a host gone silent (paced runs, docs/design.md, section 5 stale-peer rule).
// The rest of World is in world.cpp.
#include <algorithm>
#include <stdexcept>

#include "yard/core/snapshot.hpp"
#include "yard/sim/world.hpp"

namespace yard::sim {

namespace {

/// Every participant reads every topic (transport/topics.hpp), so each writer must have
/// matched `everyone`, itself included. Which roles write a topic differs (the world alone
/// writes Tick), so for its readers a participant needs at least one writer on every topic:
/// the world's events reach it once it has matched the world's writers.
bool discovered(std::size_t matched_readers, std::size_t matched_writers, std::size_t everyone) {
  return matched_readers >= everyone && matched_writers >= 1;
}

}  // namespace

bool World::all_joined() {
  inbox_.poll_hosts();
  summary_.rejected = inbox_.rejections();
  const auto& hosts = inbox_.hosts();
  if (hosts.size() < config_.participants) return false;
  // With an open roster a vehicle's agent may be among the first to announce itself, and any
  // vehicle host can join later; the stations cannot, since every vehicle plans with them.
  if (config_.open_roster && std::none_of(hosts.begin(), hosts.end(), [](const auto& entry) {
        return entry.second.role == core::ParticipantRole::stations;
      })) {
    return false;
  }
  const std::size_t everyone = std::size_t{config_.participants} + 1;
  if (!discovered(bus_.matched_readers(), bus_.matched_writers(), everyone)) return false;
  return std::all_of(hosts.begin(), hosts.end(), [everyone](const auto& entry) {
    return discovered(entry.second.matched_readers, entry.second.matched_writers, everyone);
  });
}

std::size_t World::most_matched_readers() const {
  std::size_t most = 0;
  for (const auto& [name, p] : inbox_.hosts()) most = std::max<std::size_t>(most, p.matched_readers);
  return most;
}

std::string World::participants() const {
  const std::size_t everyone = std::size_t{config_.participants} + 1;
  auto matches = [everyone](std::size_t readers, std::size_t writers) {
    if (discovered(readers, writers, everyone)) return std::string();
    return " (matched " + std::to_string(readers) + " of " + std::to_string(everyone) + " readers, " +
           std::to_string(writers) + " writers)";
  };
  std::string text = "yardsim" + matches(bus_.matched_readers(), bus_.matched_writers());
  for (const auto& [name, p] : inbox_.hosts()) {
    if (host_gone(p)) continue;
    text += ", " + name + " at tick " + std::to_string(p.tick) + matches(p.matched_readers, p.matched_writers);
  }
  return text;
}

std::string World::hosts_behind(core::Tick k) const {
  std::string text;
  for (const auto& [name, p] : inbox_.hosts()) {
    if (p.tick < k && !host_gone(p))
      text += (text.empty() ? "" : ", ") + name + " (last decided tick " + std::to_string(p.tick) + ")";
  }
  return text;
}

std::size_t World::hosts_known() const {
  return inbox_.hosts().size();
}

bool World::founding_hosts_done(core::Tick t) const {
  const auto& hosts = inbox_.hosts();
  return std::all_of(founding_hosts_.begin(), founding_hosts_.end(), [&](const std::string& name) {
    const auto& host = hosts.at(name);
    return host.tick >= t || host_gone(host);
  });
}

bool World::host_gone(const core::ParticipantStatus& host) const {
  if (!config_.open_roster || host.role != core::ParticipantRole::vehicles) return false;
  const auto capacity = static_cast<core::VehicleId>(vehicles_.size());
  for (core::VehicleId id = host.first_vehicle; id <= host.last_vehicle && id < capacity; ++id) {
    if (vehicles_[id].exit_tick < 0) return false;
  }
  return true;
}

std::string World::unserved_arrivals(core::Tick k) {
  if (!config_.open_roster) return {};
  inbox_.poll_hosts();
  summary_.rejected = inbox_.rejections();
  const auto serves = [this, k](const core::ParticipantStatus& host, core::VehicleId vehicle) {
    if (host.role != core::ParticipantRole::vehicles || vehicle < host.first_vehicle || vehicle > host.last_vehicle) {
      return false;
    }
    // Before tick 0 nobody has decided anything: the host must have matched everyone instead.
    return k > 0 ? host.tick >= k - 1 : discovered(host.matched_readers, host.matched_writers, bus_.matched_readers());
  };
  std::string missing;
  for (std::size_t i = next_arrival_; i < schedule_.size() && schedule_[i].tick == k; ++i) {
    const core::VehicleId vehicle = schedule_[i].vehicle;
    const auto& hosts = inbox_.hosts();
    if (std::any_of(hosts.begin(), hosts.end(), [&](const auto& entry) { return serves(entry.second, vehicle); })) {
      continue;
    }
    missing += (missing.empty() ? "" : ", ") + std::to_string(vehicle);
  }
  return missing;
}

std::size_t World::resend_to_hosts_behind() {
  if (recent_.empty()) return 0;
  inbox_.poll_hosts();
  const core::Tick oldest = recent_.front().tick.tick;
  std::vector<core::Tick> waited_for;
  for (const auto& [name, host] : inbox_.hosts()) {
    auto [look, first_look] = last_looks_.try_emplace(name, LastLook{host.tick, 0});
    if (first_look || look->second.decided != host.tick) {
      look->second = LastLook{host.tick, 0};
      continue;
    }
    // One that has decided nothing yet is still joining, and skips a tick it cannot decide
    // (StationHost::step, agent::VehicleHost::step); a host that is gone for good is
    // not sent to for ever.
    const core::Tick next = host.tick + 1;
    if (host.tick < 0 || next < oldest || next > sent_.tick.tick || look->second.resends >= kMaxBehindResends) {
      continue;
    }
    ++look->second.resends;
    waited_for.push_back(next);
  }
  std::sort(waited_for.begin(), waited_for.end());
  waited_for.erase(std::unique(waited_for.begin(), waited_for.end()), waited_for.end());
  for (const core::Tick t : waited_for) {
    const auto& events = recent_[static_cast<std::size_t>(t - oldest)];
    if (events.tick.tick != t) throw std::logic_error("[yard::sim::World] recent ticks are not consecutive");
    // Not Tick t itself: a host joining under way takes the first Tick it sees for the
    // run's present (StationHost::step), and a host that lacks it is left behind
    // (LockstepInbox::left_behind) and opens its readers again.
    publish_events_again(events);
  }
  summary_.behind_resends += waited_for.size();
  return waited_for.size();
}

bool World::renew_readers_if_outrun() {
  // In-process peers share this participant's fate; paced, the clock stops a silent host.
  if (config_.participants == 0 || config_.paced) return false;
  const core::Tick t = oldest_open_tick();
  const bool outrun = !complete(t) && inbox_.hosts_done(t) > 0;
  if (!stall_watch_.check(bus_, t, outrun)) return false;
  // A participant that joined again has written nothing: RunConfig is for readers yet to come.
  if (stall_watch_.rejoined_last()) bus_.publish(run_config());
  return true;
}

std::string World::missing_states(core::Tick k) const {
  std::string missing;
  auto it = received_.find(k);
  for (std::size_t id = 0; id < vehicles_.size(); ++id) {
    if (!vehicles_[id].active) continue;
    if (it != received_.end() && it->second.count(static_cast<core::VehicleId>(id)) != 0U) continue;
    missing += (missing.empty() ? "" : ", ") + std::to_string(id);
  }
  return missing;
}

bool World::expected_at(core::VehicleId id, core::Tick t) const {
  // Every vehicle sends a state each tick from its arrival up to the tick it leaves in. Ticks
  // are checked in order, so a departure after the last checked tick is not known yet.
  const auto& v = vehicles_[id];
  return v.arrived && schedule_[id].tick <= t && (v.exit_tick < 0 || v.exit_tick >= t);
}

core::VehicleState World::held_state(core::VehicleId id, core::Tick t) const {
  const auto& v = vehicles_[id];
  core::VehicleState held = v.has_last ? v.last : core::arrived_vehicle(schedule_[id]);
  core::Snapshot events;
  events.tick = t;
  for (const auto& c : v.completions_due) {
    if (c.tick <= t) events.completions.push_back(c);
  }
  for (const auto& f : v.failures_due) {
    if (f.tick <= t) events.failures.push_back(f);
  }
  held = core::apply_events(yard_, events, held);
  held.tick = t;
  held.path.clear();
  held.plan_blocked = true;
  held.run_id = run_id_;
  return held;
}

std::string World::stop_silent(core::Tick t) {
  std::vector<core::VehicleId> stopped;
  const auto heard = received_.find(t);
  for (std::size_t id = 0; id < vehicles_.size(); ++id) {
    const auto vehicle = static_cast<core::VehicleId>(id);
    auto& v = vehicles_[id];
    if (v.stopped || !expected_at(vehicle, t)) continue;
    if (heard != received_.end() && heard->second.count(vehicle) != 0U) continue;
    v.stopped = true;
    v.stopped_at = t;
    stopped.push_back(vehicle);
    // Where it stands as of the newest tick opened, with every event sent to it since.
    bus_.publish(held_state(vehicle, std::max(t, sent_.tick.tick)));
  }
  if (stopped.empty()) return {};
  summary_.stopped_vehicles += static_cast<std::uint32_t>(stopped.size());
  std::string ids;
  for (std::size_t i = 0; i < stopped.size(); ++i) {
    // Runs of consecutive ids as ranges: a host serves a range.
    std::size_t j = i;
    while (j + 1 < stopped.size() && stopped[j + 1] == stopped[j] + 1) ++j;
    ids += (ids.empty() ? "" : ", ") + std::to_string(stopped[i]) +
           (j > i ? "-" + std::to_string(stopped[j]) : std::string());
    i = j;
  }
  std::string line = "tick " + std::to_string(t) + ": no state from vehicle(s) " + ids +
                     " in time; stopped where they were, planned around as obstacles until heard from again";
  summary_.incidents.push_back(line);
  return line;
}

}  // namespace yard::sim
