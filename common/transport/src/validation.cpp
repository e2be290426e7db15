#include "yard/transport/validation.hpp"
#include <limits>

#include "yard/core/station_rules.hpp"
#include "yard/transport/topics.hpp"

namespace yard::transport {
namespace {

constexpr const char* kRejectionNames[kRejectionKinds] = {
    "wrong_run",     "wrong_sender",    "conflicting_claim", "unknown_vehicle", "unknown_station", "cell_off_grid",
    "cell_not_road", "impossible_move", "bad_path",          "out_of_range",    "from_the_future", "undecodable"};

constexpr std::int32_t kMaxTrustMicro = 10'000'000;
constexpr std::uint8_t kLastStatus = static_cast<std::uint8_t>(core::VehicleStatus::stranded);
constexpr std::uint8_t kLastRole = static_cast<std::uint8_t>(core::ParticipantRole::vehicles);

std::string vehicle_sample(const char* topic, core::VehicleId v, core::Tick t) {
  return std::string(topic) + " of vehicle " + std::to_string(v) + " at tick " + std::to_string(t);
}

}  // namespace

const char* to_string(Rejection reason) {
  const auto i = static_cast<std::size_t>(reason);
  return i < kRejectionKinds ? kRejectionNames[i] : "unknown";
}

std::uint64_t RejectionCounts::total() const {
  std::uint64_t sum = 0;
  for (auto n : by_reason) sum += n;
  return sum;
}

std::string RejectionCounts::describe() const {
  std::string text;
  for (std::size_t i = 0; i < kRejectionKinds; ++i) {
    if (by_reason[i] == 0) continue;
    text += (text.empty() ? "" : ", ") + std::string(kRejectionNames[i]) + " " + std::to_string(by_reason[i]);
  }
  return text.empty() ? "none" : text;
}

void MessageValidator::join(const core::RunConfig& run, SenderId world) {
  run_ = run;
  world_ = world;
  joined_ = true;
}

Verdict MessageValidator::reject(Rejection reason, const std::string& what) {
  if (reason == Rejection::from_the_future) {
    count(reason, what + " (the newest Tick here is " + std::to_string(newest_tick_) + ")");
    return Verdict::reject;
  }
  count(reason, what);
  return Verdict::reject;
}

bool MessageValidator::known_station(core::StationId id) const {
  return id < yard_.stations().size();
}

Verdict MessageValidator::check(const Received<core::RunConfig>& r) {
  const std::string what = "RunConfig " + std::to_string(r.sample.run_id);
  if (!joined_) return Verdict::hold;
  if (r.sample != run_) return reject(Rejection::wrong_run, what);
  if (r.sender != world_) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

Verdict MessageValidator::check(const Received<core::TickMessage>& r) {
  const auto& t = r.sample;
  const std::string what = std::string(kTopic<core::TickMessage>.name) + " " + std::to_string(t.tick);
  if (!joined_) return Verdict::hold;
  if (t.run_id != run_.run_id) return reject(Rejection::wrong_run, what);
  if (t.tick < 0 || t.arrivals > run_.vehicle_capacity || t.completions > run_.vehicle_capacity ||
      t.failures > run_.vehicle_capacity || t.vehicles_expected > run_.vehicle_capacity ||
      t.stale.size() > t.vehicles_expected) {
    return reject(Rejection::out_of_range, what);
  }
  for (std::size_t i = 0; i < t.stale.size(); ++i) {
    if (t.stale[i] >= run_.vehicle_capacity) return reject(Rejection::unknown_vehicle, what);
    if (i > 0 && t.stale[i] <= t.stale[i - 1]) return reject(Rejection::out_of_range, what);
  }
  for (std::size_t i = 0; i < t.stale_stations.size(); ++i) {
    if (!known_station(t.stale_stations[i])) return reject(Rejection::unknown_station, what);
    if (i > 0 && t.stale_stations[i] <= t.stale_stations[i - 1]) return reject(Rejection::out_of_range, what);
  }
  // yardsim opens k+1 only once every participant has decided k.
  if (newest_tick_ >= 0 && t.tick > newest_tick_ + future_lead()) return reject(Rejection::from_the_future, what);
  if (r.sender != world_) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

Verdict MessageValidator::check(const Received<core::Arrival>& r) {
  const auto& a = r.sample;
  const std::string what = vehicle_sample(kTopic<core::Arrival>.name, a.vehicle, a.tick);
  if (!joined_) return Verdict::hold;
  if (a.run_id != run_.run_id) return reject(Rejection::wrong_run, what);
  if (a.vehicle >= run_.vehicle_capacity) return reject(Rejection::unknown_vehicle, what);
  if (a.tick < 0 || a.charge_need < 0 || a.trust_micro < 0 || a.trust_micro > kMaxTrustMicro) {
    return reject(Rejection::out_of_range, what);
  }
  // Events of k go out before Tick k, and only after every participant decided k-1.
  if (newest_tick_ >= 0 && a.tick > newest_tick_ + future_lead()) return reject(Rejection::from_the_future, what);
  if (r.sender != world_) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

template <typename Event>
static std::optional<Rejection> event_content(const Event& e, const core::RunConfig& run, std::size_t stations,
                                              core::Tick latest_plausible) {
  if (e.run_id != run.run_id) return Rejection::wrong_run;
  if (e.vehicle >= run.vehicle_capacity) return Rejection::unknown_vehicle;
  if (e.station >= stations) return Rejection::unknown_station;
  if (e.tick < 0) return Rejection::out_of_range;
  if (e.tick > latest_plausible) return Rejection::from_the_future;
  return std::nullopt;
}

Verdict MessageValidator::check(const Received<core::TaskCompletion>& r) {
  if (!joined_) return Verdict::hold;
  const std::string what = vehicle_sample(kTopic<core::TaskCompletion>.name, r.sample.vehicle, r.sample.tick);
  if (auto why = event_content(
          r.sample, run_, yard_.stations().size(),
          newest_tick_ >= 0 ? newest_tick_ + future_lead() : core::Tick{std::numeric_limits<core::Tick>::max()}))
    return reject(*why, what);
  if (r.sender != world_) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

Verdict MessageValidator::check(const Received<core::InspectionFailure>& r) {
  if (!joined_) return Verdict::hold;
  const std::string what = vehicle_sample(kTopic<core::InspectionFailure>.name, r.sample.vehicle, r.sample.tick);
  if (auto why = event_content(
          r.sample, run_, yard_.stations().size(),
          newest_tick_ >= 0 ? newest_tick_ + future_lead() : core::Tick{std::numeric_limits<core::Tick>::max()}))
    return reject(*why, what);
  if (r.sender != world_) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

std::optional<Rejection> MessageValidator::content(const core::VehicleState& s, const core::VehicleState* previous,
                                                   bool first) const {
  if (s.run_id != run_.run_id) return Rejection::wrong_run;
  if (newest_tick_ >= 0 && s.tick > newest_tick_ + future_lead()) return Rejection::from_the_future;
  if (s.vehicle >= run_.vehicle_capacity) return Rejection::unknown_vehicle;
  if (static_cast<std::uint8_t>(s.status) > kLastStatus || s.remaining > core::kAllTasks || s.completed > 4 ||
      s.tick < 0 || s.charge_remaining < 0 || s.entry_tick < 0 || s.entry_tick > s.tick || s.trust_micro < 0 ||
      s.trust_micro > kMaxTrustMicro || s.status_since > s.tick || s.request_since > s.tick) {
    return Rejection::out_of_range;
  }
  for (core::StationId id : {s.station, s.assignment, s.entry_request}) {
    if (id != core::kNoStation && id != core::kToExit && !known_station(id)) return Rejection::unknown_station;
  }
  if (s.station == core::kToExit) return Rejection::unknown_station;
  if (s.bay >= 0 &&
      (!known_station(s.station) || static_cast<std::size_t>(s.bay) >= yard_.station(s.station).bays.size())) {
    return Rejection::out_of_range;
  }
  if (!plain_cell(s.cell)) return Rejection::cell_off_grid;
  if (core::is_on_road(s) && !yard_.drivable(s.cell)) return Rejection::cell_not_road;
  if (s.path.size() > core::kMaxPathLength) return Rejection::bad_path;
  core::Cell before = core::is_on_road(s) ? s.cell : core::kOffRoad;
  for (core::Cell c : s.path) {
    if (!plain_cell(c) || (c != core::kOffRoad && !yard_.drivable(c))) return Rejection::bad_path;
    // Off the road (into a station, or outside) and back on again is how a path crosses a
    // station or enters the yard; on the road, each step is to a cell the yard allows.
    if (before != core::kOffRoad && c != core::kOffRoad && before != c && !yard_.can_move(before, c)) {
      return Rejection::bad_path;
    }
    before = c;
  }
  if (previous != nullptr && !core::legal_step(yard_, *previous, s)) return Rejection::impossible_move;
  if (first && !core::legal_first_state(yard_, s)) return Rejection::impossible_move;
  return std::nullopt;
}

Verdict MessageValidator::check(const Received<core::VehicleState>& r, const core::VehicleState* previous, bool first) {
  const auto& s = r.sample;
  if (!joined_) return Verdict::hold;
  const std::string what = vehicle_sample(kTopic<core::VehicleState>.name, s.vehicle, s.tick);
  if (auto why = content(s, previous, first)) return reject(*why, what);
  if (r.sender == world_) return Verdict::accept;  // a stopped vehicle (see check of ParticipantStatus)
  auto claim = vehicle_claims_.upper_bound(s.vehicle);
  if (claim == vehicle_claims_.begin()) return Verdict::hold;
  --claim;
  if (s.vehicle > claim->second.last) return Verdict::hold;
  if (claim->second.sender != r.sender) {
    if (pending_.count(r.sender) != 0U) return Verdict::hold;
    return reject(Rejection::wrong_sender, what);
  }
  return Verdict::accept;
}

std::optional<Rejection> MessageValidator::content(const core::StationStatus& s) const {
  if (s.run_id != run_.run_id) return Rejection::wrong_run;
  if (newest_tick_ >= 0 && s.tick > newest_tick_ + future_lead()) return Rejection::from_the_future;
  if (!known_station(s.station)) return Rejection::unknown_station;
  const auto& station = yard_.station(s.station);
  const auto bays = static_cast<std::size_t>(station.capacity);
  if (s.tick < 0 || s.capacity != station.capacity || s.occupants.size() > bays || s.admitted.size() > bays) {
    return Rejection::out_of_range;
  }
  for (const auto* list : {&s.occupants, &s.admitted}) {
    for (const auto& o : *list) {
      if (o.vehicle >= run_.vehicle_capacity) return Rejection::unknown_vehicle;
      if (o.bay < 0 || static_cast<std::size_t>(o.bay) >= station.bays.size()) return Rejection::out_of_range;
    }
  }
  return std::nullopt;
}

Verdict MessageValidator::check(const Received<core::StationStatus>& r) {
  if (!joined_) return Verdict::hold;
  const std::string what = std::string(kTopic<core::StationStatus>.name) + " of station " +
                           std::to_string(r.sample.station) + " at tick " + std::to_string(r.sample.tick);
  if (auto why = content(r.sample)) return reject(*why, what);
  if (r.sender == world_) return Verdict::accept;  // a stopped station (World::stop_silent)
  if (station_hosts_.count(r.sender) == 0U) return Verdict::hold;
  const auto [bound, fresh] = station_senders_.emplace(r.sample.station, r.sender);
  if (!fresh && bound->second != r.sender) return reject(Rejection::wrong_sender, what);
  return Verdict::accept;
}

Verdict MessageValidator::check(const Received<core::ParticipantStatus>& r) {
  const auto& p = r.sample;
  const std::string what = "ParticipantStatus [" + p.name + "]";
  if (static_cast<std::uint8_t>(p.role) > kLastRole || p.name.empty() || p.tick < -1 ||
      (p.role == core::ParticipantRole::vehicles && p.first_vehicle > p.last_vehicle)) {
    return reject(Rejection::out_of_range, what);
  }
  // A host names its run from its first decided tick on; before that it has joined none.
  if (joined_ && p.tick >= 0 && p.run_id != run_.run_id) return reject(Rejection::wrong_run, what);
  if (joined_ && newest_tick_ >= 0 && p.tick > newest_tick_ + future_lead())
    return reject(Rejection::from_the_future, what);
  // A sample whose writer the bus could not name (one it has not discovered, or no longer
  // knows) names no participant: as a claim it would hold the ids against the real host.
  if (r.sender == kUnknownSender) return reject(Rejection::wrong_sender, what + " from an unknown writer");
  auto named = names_.find(p.name);
  if (named != names_.end() && named->second != r.sender && gone(named->second)) {
    hand_over(named->second, r.sender, p.name);
    named = names_.find(p.name);
  }
  if (named != names_.end() && named->second != r.sender) {
    if (run_.paced) pending_[r.sender] = true;
    return reject(Rejection::conflicting_claim, what);
  }
  if (named == names_.end() && roster_closed_) return reject(Rejection::conflicting_claim, what + " after the start");
  if (p.role == core::ParticipantRole::vehicles) {
    // Any other claimant whose range overlaps [first, last] holds it already.
    for (const auto& [first, claim] : vehicle_claims_) {
      if (claim.sender == r.sender && first == p.first_vehicle && claim.last == p.last_vehicle) continue;
      if (first <= p.last_vehicle && p.first_vehicle <= claim.last) return reject(Rejection::conflicting_claim, what);
    }
    vehicle_claims_[p.first_vehicle] = Claim{p.first_vehicle, p.last_vehicle, r.sender};
  } else if (p.role == core::ParticipantRole::stations) {
    station_hosts_[r.sender] = true;
  }
  names_.emplace(p.name, r.sender);
  auto& heard = last_heard_[r.sender];
  heard = std::max(heard, p.tick);
  return Verdict::accept;
}

std::string MessageValidator::unclaimed(bool stations) const {
  std::string missing;
  auto add = [&](const std::string& what) { missing += (missing.empty() ? "" : ", ") + what; };
  // With an open roster each vehicle's host joins before its arrival, and yardsim waits for it.
  core::VehicleId next = run_.open_roster ? run_.vehicle_capacity : 0;  // the lowest id not covered yet
  for (const auto& [first, claim] : vehicle_claims_) {
    if (next >= run_.vehicle_capacity) break;
    if (first > next) {
      const core::VehicleId last = std::min<core::VehicleId>(first, run_.vehicle_capacity) - 1;
      add("vehicles " + std::to_string(next) + "-" + std::to_string(last));
    }
    next = std::max(next, claim.last + 1);
  }
  if (next < run_.vehicle_capacity) {
    add("vehicles " + std::to_string(next) + "-" + std::to_string(run_.vehicle_capacity - 1));
  }
  if (stations && station_hosts_.empty()) add("a stations host");
  return missing;
}

bool MessageValidator::gone(SenderId sender) const {
  if (!run_.paced) return false;  // in lockstep a silent host stops the run instead
  const auto it = last_heard_.find(sender);
  const core::Tick heard = it == last_heard_.end() ? -1 : it->second;
  return newest_tick_ - heard > kSilentTicks;
}

void MessageValidator::hand_over(SenderId from, SenderId to, const std::string& name) {
  for (auto& [first, claim] : vehicle_claims_) {
    if (claim.sender == from) claim.sender = to;
  }
  for (auto& [station, sender] : station_senders_) {
    if (sender == from) sender = to;
  }
  if (station_hosts_.erase(from) != 0U) station_hosts_[to] = true;
  names_[name] = to;
  pending_.erase(to);
  const auto heard = last_heard_[from];
  last_heard_.erase(from);
  ++handovers_;
  last_handover_ = "[" + name + "], silent since tick " + std::to_string(heard) +
                   ", is served by a new participant from tick " + std::to_string(newest_tick_) + " (restarted)";
}

}  // namespace yard::transport
