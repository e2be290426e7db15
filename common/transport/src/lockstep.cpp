#include "yard/transport/lockstep.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>

namespace yard::transport {

LockstepInbox::LockstepInbox(Bus& bus, const core::Yard& yard) : bus_(bus), validator_(yard) {
  // Before its first status a station is agreed to be what its host starts from: empty.
  for (std::size_t i = 0; i < yard.stations().size(); ++i) {
    core::StationStatus empty;
    empty.station = static_cast<core::StationId>(i);
    empty.tick = -1;
    empty.capacity = static_cast<std::uint16_t>(yard.station(empty.station).capacity);
    agreed_stations_.emplace(empty.station, empty);
  }
}

void LockstepInbox::join(const Received<core::RunConfig>& run) {
  if (!validator_.joined()) validator_.join(run.sample, run.sender);
}

void LockstepInbox::rejected(Verdict verdict) {
  if (verdict != Verdict::reject) return;
  const auto& counts = validator_.counts();
  for (std::size_t i = 0; i < kRejectionKinds; ++i) {
    if (counts.by_reason[i] == reported_.by_reason[i]) continue;
    reported_.by_reason[i] = counts.by_reason[i];
    const auto n = counts.by_reason[i];
    if (on_rejection && (n <= 10 || n % 1000 == 0)) {
      on_rejection("dropped " + validator_.last_rejection() + " (" + std::to_string(n) + " so far)");
    }
  }
}

template <typename T>
void LockstepInbox::hold(std::vector<Received<T>>& held, const Received<T>& r) {
  // A host's claim comes within its first ticks; a sender that never claims is not waited for
  // without bound.
  constexpr std::size_t kMostHeld = 4096;
  if (held.size() >= kMostHeld) {
    validator_.count(Rejection::wrong_sender, "a sample held for a claim that never came");
    held.erase(held.begin());
    rejected(Verdict::reject);
  }
  held.push_back(r);
}

void LockstepInbox::handle(const Received<core::VehicleState>& r) {
  const auto& s = r.sample;
  const core::VehicleState* previous = nullptr;
  if (auto it = vehicles_.find(s.tick - 1); it != vehicles_.end()) {
    if (auto v = it->second.find(s.vehicle); v != it->second.end()) previous = &v->second;
  }
  bool first = false;
  if (auto it = arrivals_.find(s.tick); it != arrivals_.end()) first = it->second.count(s.vehicle) != 0U;
  const Verdict verdict = validator_.check(r, previous, first);
  if (verdict == Verdict::accept && r.sender == validator_.world()) {
    auto& latest = stopped_[s.vehicle];
    if (s.tick >= latest.tick) latest = s;
    return;
  }
  if (verdict == Verdict::accept) vehicles_[s.tick][s.vehicle] = s;
  if (verdict == Verdict::hold) hold(held_states_, r);
  rejected(verdict);
}

void LockstepInbox::handle(const Received<core::StationStatus>& r) {
  const Verdict verdict = validator_.check(r);
  if (verdict == Verdict::accept && r.sender == validator_.world()) {
    auto& latest = stopped_stations_[r.sample.station];
    if (r.sample.tick >= latest.tick) latest = r.sample;
    return;
  }
  if (verdict == Verdict::accept) stations_[r.sample.tick][r.sample.station] = r.sample;
  if (verdict == Verdict::hold) hold(held_statuses_, r);
  rejected(verdict);
}

void LockstepInbox::poll() {
  std::vector<Received<core::RunConfig>> configs;
  bus_.receive(configs);
  for (const auto& c : configs) {
    // yardsim's RunConfig comes again; a copy whose writer the bus could not name would make
    // every unnamed sender yardsim.
    if (!validator_.joined() && c.sender != kUnknownSender) validator_.join(c.sample, c.sender);
    rejected(validator_.check(c));
  }
  if (!validator_.joined()) {
    // Claims may come before the run; they wait on the bus, like everything else, until then.
    count_undecodable();
    return;
  }
  std::vector<Received<core::TickMessage>> ticks;
  bus_.receive(ticks);
  // Oldest first: Tick k+1 is only plausible once Tick k has been seen.
  std::sort(ticks.begin(), ticks.end(), [](const auto& a, const auto& b) { return a.sample.tick < b.sample.tick; });
  for (const auto& t : ticks) {
    const Verdict verdict = validator_.check(t);
    if (verdict == Verdict::accept) {
      ticks_[t.sample.tick] = t.sample;
      validator_.saw_tick(t.sample.tick);
      if (!first_tick_) first_tick_ = t.sample.tick;
    }
    rejected(verdict);
  }
  // After the ticks, so that a host that fell behind (paced runs) does not take its peers'
  // statuses of ticks it has not read yet for statuses from the future; before the states,
  // so that a host's first states find its claim in the same poll.
  std::vector<Received<core::ParticipantStatus>> presence;
  bus_.receive(presence);
  for (const auto& p : presence) {
    const Verdict verdict = validator_.check(p);
    if (verdict == Verdict::accept) {
      matched_readers_by_sender_[p.sender] = p.sample.matched_readers;
      newest_peer_tick_ = std::max(newest_peer_tick_, p.sample.tick);
    }
    rejected(verdict);
  }
  auto events = [this](auto& by_tick, auto& received) {
    bus_.receive(received);
    for (const auto& e : received) {
      const Verdict verdict = validator_.check(e);
      if (verdict == Verdict::accept) by_tick[e.sample.tick][e.sample.vehicle] = e.sample;
      rejected(verdict);
    }
  };
  std::vector<Received<core::Arrival>> arrivals;
  events(arrivals_, arrivals);
  std::vector<Received<core::TaskCompletion>> completions;
  events(completions_, completions);
  std::vector<Received<core::InspectionFailure>> failures;
  events(failures_, failures);
  // Held samples first: they are older.
  auto held_states = std::exchange(held_states_, {});
  for (const auto& r : held_states) handle(r);
  auto held_statuses = std::exchange(held_statuses_, {});
  for (const auto& r : held_statuses) handle(r);
  std::vector<Received<core::VehicleState>> states;
  bus_.receive(states);
  // By tick, so that each state finds the state of the tick before when both came at once.
  std::stable_sort(states.begin(), states.end(),
                   [](const auto& a, const auto& b) { return a.sample.tick < b.sample.tick; });
  for (const auto& r : states) handle(r);
  std::vector<Received<core::StationStatus>> statuses;
  bus_.receive(statuses);
  for (const auto& r : statuses) handle(r);
  count_undecodable();
}

void LockstepInbox::count_undecodable() {
  // Such samples never become messages, so check() never sees them; the backend counts them.
  const std::uint64_t undecodable = bus_.undecodable_samples();
  if (undecodable <= undecodable_counted_) return;
  validator_.count(Rejection::undecodable, "a sample whose bytes do not decode as its topic's type",
                   undecodable - undecodable_counted_);
  undecodable_counted_ = undecodable;
  rejected(Verdict::reject);
}

std::optional<core::VehicleState> LockstepInbox::stopped_state(core::VehicleId vehicle) const {
  auto it = stopped_.find(vehicle);
  if (it == stopped_.end()) return std::nullopt;
  return it->second;
}

std::optional<core::StationStatus> LockstepInbox::stopped_status(core::StationId station) const {
  auto it = stopped_stations_.find(station);
  if (it == stopped_stations_.end()) return std::nullopt;
  return it->second;
}

std::optional<core::TickMessage> LockstepInbox::tick(core::Tick k) const {
  auto it = ticks_.find(k);
  if (it == ticks_.end()) return std::nullopt;
  return it->second;
}

std::optional<core::Tick> LockstepInbox::newest_tick() const {
  if (ticks_.empty()) return std::nullopt;
  return ticks_.rbegin()->first;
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

std::size_t LockstepInbox::fresh_state_count(core::Tick k) const {
  const auto t = tick(k);
  auto it = vehicles_.find(k - 1);
  if (!t || it == vehicles_.end()) return 0;
  std::size_t n = 0;
  for (const auto& [id, state] : it->second) {
    n += std::binary_search(t->stale.begin(), t->stale.end(), id) ? 0U : 1U;
  }
  return n;
}

bool LockstepInbox::ready_for(core::Tick k, std::size_t stations) const {
  if (!has_events_of(k)) return false;
  const auto t = tick(k);
  if (t->final_tick) return true;
  // Claims go to whoever makes them first: the run starts only once every real host has
  // been heard, so that one joining later finds every claim taken (MessageValidator::unclaimed).
  if (k == 0) return validator_.unclaimed(stations > 0).empty();
  // A stale vehicle counts only with a state to stand for it: a host that joined under way
  // waits for yardsim's word on one it never saw, or it would plan as if the vehicle were
  // not there.
  std::size_t known_stale = 0;
  for (core::VehicleId id : t->stale) known_stale += stand_in_for(id) != nullptr ? 1U : 0U;
  return fresh_state_count(k) + known_stale >= t->vehicles_expected && station_count_for(k) >= stations;
}

const core::VehicleState* LockstepInbox::stand_in_for(core::VehicleId vehicle) const {
  if (auto it = agreed_.find(vehicle); it != agreed_.end()) return &it->second;
  // Only a host that joined under way lacks an agreed state: it has yardsim's word.
  if (auto held = stopped_.find(vehicle); held != stopped_.end()) return &held->second;
  return nullptr;
}

const core::StationStatus* LockstepInbox::stand_in_for_station(core::StationId station) const {
  const core::StationStatus* status = nullptr;
  // The empty status a station starts from is agreed only by hosts that saw the run begin.
  auto agreed = agreed_stations_.find(station);
  if (agreed != agreed_stations_.end() && (agreed->second.tick >= 0 || first_tick_ == 0)) status = &agreed->second;
  // yardsim's word, for a host that joined under way: newer than any status of the
  // station's last outage, and equal to what everyone else agreed on in this one.
  auto held = stopped_stations_.find(station);
  if (held != stopped_stations_.end() && (status == nullptr || held->second.tick > status->tick)) {
    status = &held->second;
  }
  return status;
}

std::vector<core::StationStatus> LockstepInbox::stations_for(core::Tick k) const {
  const auto t = tick(k);
  if (!t || t->stale_stations.empty()) return station_statuses(k - 1);
  const auto& stale = t->stale_stations;
  std::vector<core::StationStatus> out;
  if (auto it = stations_.find(k - 1); it != stations_.end()) {
    for (const auto& [id, s] : it->second) {
      if (!std::binary_search(stale.begin(), stale.end(), id)) out.push_back(s);
    }
  }
  for (core::StationId id : stale) {
    const core::StationStatus* status = stand_in_for_station(id);
    if (status == nullptr) continue;
    out.push_back(*status);
    out.back().tick = k - 1;
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.station < b.station; });
  return out;
}

std::size_t LockstepInbox::station_count_for(core::Tick k) const {
  const auto t = tick(k);
  if (!t || t->stale_stations.empty()) return station_status_count(k - 1);
  return stations_for(k).size();
}

std::size_t LockstepInbox::most_matched_readers() const {
  std::size_t most = 0;
  for (const auto& [sender, readers] : matched_readers_by_sender_) most = std::max(most, readers);
  return most;
}

std::vector<core::VehicleState> LockstepInbox::vehicles_for(core::Tick k) const {
  const auto t = tick(k);
  if (!t || t->stale.empty()) return vehicle_states(k - 1);
  std::vector<core::VehicleState> out;
  if (auto it = vehicles_.find(k - 1); it != vehicles_.end()) {
    for (const auto& [id, v] : it->second) {
      if (!std::binary_search(t->stale.begin(), t->stale.end(), id)) out.push_back(v);
    }
  }
  for (core::VehicleId id : t->stale) {
    if (const core::VehicleState* state = stand_in_for(id)) out.push_back(*state);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.vehicle < b.vehicle; });
  return out;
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
    add("vehicle states of tick " + std::to_string(k - 1), fresh_state_count(k),
        t->vehicles_expected - std::min<std::size_t>(t->vehicles_expected, t->stale.size()));
    std::size_t unknown_stale = 0;
    for (core::VehicleId id : t->stale) unknown_stale += agreed_.count(id) == 0U && stopped_.count(id) == 0U ? 1U : 0U;
    add("yardsim's word on stale vehicles never seen by this host", t->stale.size() - unknown_stale, t->stale.size());
    add("station statuses of tick " + std::to_string(k - 1) + " (or an agreed one for each stale station)",
        station_count_for(k), stations);
  }
  if (k == 0) {
    if (const auto unclaimed = validator_.unclaimed(stations > 0); !unclaimed.empty()) {
      missing += (missing.empty() ? "" : "; ") + std::string("a claim on ") + unclaimed;
    }
  }
  return missing;
}

core::Snapshot LockstepInbox::snapshot(const core::Yard& yard, core::Tick k) const {
  core::Snapshot s;
  s.tick = k;
  s.vehicles = vehicles_for(k);
  if (const auto t = tick(k)) {
    for (core::VehicleId id : t->stale) {
      if (agreed_.count(id) != 0U || stopped_.count(id) != 0U) s.stale.push_back(id);
    }
  }
  s.stations = stations_for(k);
  if (const auto t = tick(k)) s.stale_stations = t->stale_stations;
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
  for (auto& v : vehicles_for(k)) {
    const auto id = v.vehicle;
    agreed_.insert_or_assign(id, std::move(v));
  }
  // Only statuses heard in time: a stale station's agreed status stays the one it was, with
  // the tick it was decided in.
  if (const auto t = tick(k); t && k > 0) {
    for (const auto& status : station_statuses(k - 1)) {
      if (std::binary_search(t->stale_stations.begin(), t->stale_stations.end(), status.station)) continue;
      agreed_stations_.insert_or_assign(status.station, status);
    }
  }
  if (auto it = arrivals_.find(k); it != arrivals_.end()) {
    for (const auto& [id, a] : it->second) {
      // Not seen yet: outside the yard, as of the tick before it arrived.
      auto outside = core::arrived_vehicle(a);
      outside.tick = a.tick - 1;
      agreed_.try_emplace(id, outside);
    }
  }
  auto drop = [k](auto& by_tick) { by_tick.erase(by_tick.begin(), by_tick.lower_bound(k - 1)); };
  // A held sample whose tick is over never found a claimant: it came from an impostor.
  auto expire = [&](auto& held) {
    const auto before = held.size();
    std::erase_if(held, [k](const auto& r) { return r.sample.tick < k - 1; });
    for (auto n = held.size(); n < before; ++n) {
      validator_.count(Rejection::wrong_sender, "a sample of a past tick from a participant that claimed nothing");
    }
    if (held.size() < before) rejected(Verdict::reject);
  };
  expire(held_states_);
  expire(held_statuses_);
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
  publish_status(Clock::now());
}

void Presence::publish_status(Clock::time_point now) {
  bus_.publish(status_);
  reported_at_ = now;
  unreported_change_ = false;
}

bool Presence::refresh_matches() {
  const auto readers = static_cast<std::uint32_t>(std::min<std::size_t>(bus_.matched_readers(), UINT32_MAX));
  const auto writers = static_cast<std::uint32_t>(std::min<std::size_t>(bus_.matched_writers(), UINT32_MAX));
  const bool changed = readers != status_.matched_readers || writers != status_.matched_writers;
  status_.matched_readers = readers;
  status_.matched_writers = writers;
  return changed;
}

bool Presence::report_discovery(std::size_t reported, bool left_behind, Clock::time_point now) {
  if (status_.tick >= 0) return false;
  const bool rejoined = watch_.check(bus_, reported, left_behind, now);
  if (refresh_matches()) unreported_change_ = true;
  if (rejoined || (unreported_change_ && now - reported_at_ >= kReportEvery)) publish_status(now);
  if (rejoined) note_ = watch_.note();
  return rejoined;
}

bool Presence::report_waiting(const LockstepInbox& inbox, core::Tick waiting_for) {
  if (status_.tick < 0) return report_discovery(inbox.most_matched_readers(), inbox.left_behind(waiting_for));
  if (!stall_watch_.check(bus_, waiting_for, inbox.outrun(waiting_for))) return false;
  note_ = stall_watch_.note();
  return true;
}

void Presence::decided(core::Tick k, std::uint64_t run_id) {
  refresh_matches();
  status_.tick = k;
  status_.run_id = run_id;
  publish_status(Clock::now());
}

}  // namespace yard::transport
