#include "rogue.hpp"

#include "yard/core/station_rules.hpp"

namespace yard::testing {
using transport::kTopic;
namespace {

// Marks the rogue's own states, which DDS hands back to it, so that it attacks only real ones.
constexpr std::uint64_t kForged = 0x726f677565ULL;

}  // namespace

Rogue::Rogue(const core::Yard& yard, transport::Bus& bus, std::uint64_t seed) : yard_(yard), bus_(bus), random_(seed) {}

void Rogue::listen() {
  std::vector<transport::Received<core::RunConfig>> configs;
  bus_.receive(configs);
  for (const auto& [config, sender] : configs) {
    if (config.seed == kForged)
      self_ = sender;  // a blind forgery come back
    else if (!joined_) {
      run_ = config;
      world_ = sender;
      joined_ = true;
    }
  }
  // Only yardsim's ticks: the rogue's own forgeries come back to it too.
  std::vector<transport::Received<core::TickMessage>> ticks;
  bus_.receive(ticks);
  for (const auto& [t, sender] : ticks) {
    if (!joined_ || sender != world_ || t.run_id != run_.run_id) continue;
    newest_ = std::max(newest_, t.tick);
    over_ = over_ || t.final_tick;
    expected_states_[t.tick] = t.vehicles_expected - std::min<std::size_t>(t.stale.size(), t.vehicles_expected);
    const std::size_t stations = yard_.stations().size();
    expected_statuses_[t.tick] = stations - std::min(t.stale_stations.size(), stations);
  }
  std::vector<transport::Received<core::VehicleState>> states;
  bus_.receive(states);
  for (auto& [s, sender] : states) {
    if (s.plan_hash == kForged) self_ = sender;
    if (s.run_id != run_.run_id || s.plan_hash == kForged) continue;
    states_heard_[s.tick].insert(s.vehicle);
    if (s.tick > newest_) continue;
    auto& latest = latest_[s.vehicle];
    if (s.tick >= latest.tick) latest = std::move(s);
  }
  std::vector<transport::Received<core::Arrival>> a;
  std::vector<transport::Received<core::TaskCompletion>> c;
  std::vector<transport::Received<core::InspectionFailure>> f;
  std::vector<transport::Received<core::StationStatus>> st;
  std::vector<transport::Received<core::ParticipantStatus>> p;
  bus_.receive(a);
  bus_.receive(c);
  bus_.receive(f);
  bus_.receive(st);
  bus_.receive(p);
  for (const auto& [status, sender] : p) {
    if (!joined_ || sender == self_) continue;
    if (status.role == core::ParticipantRole::vehicles && status.first_vehicle <= status.last_vehicle) {
      auto& last = claims_[status.first_vehicle];
      last = std::max(last, status.last_vehicle);
    }
    if (status.role == core::ParticipantRole::stations) stations_claimed_ = true;
    if (status.run_id == run_.run_id) newest_decided_ = std::max(newest_decided_, status.tick);
  }
  for (const auto& [status, sender] : st) {
    if (joined_ && sender != self_ && status.run_id == run_.run_id) statuses_heard_[status.tick].insert(status.station);
  }
  auto heard = [this](const auto& received) {
    for (const auto& r : received) {
      if (r.sender == self_) continue;
      senders_.insert(r.sender);
      ++heard_[transport::kTopic<std::decay_t<decltype(r.sample)>>.name];
    }
  };
  // Only the last few ticks are ever compared.
  expected_states_.erase(expected_states_.begin(), expected_states_.lower_bound(newest_ - 8));
  states_heard_.erase(states_heard_.begin(), states_heard_.lower_bound(newest_ - 8));
  expected_statuses_.erase(expected_statuses_.begin(), expected_statuses_.lower_bound(newest_ - 8));
  statuses_heard_.erase(statuses_heard_.begin(), statuses_heard_.lower_bound(newest_ - 8));
  heard(configs);
  heard(ticks);
  heard(states);
  heard(a);
  heard(c);
  heard(f);
  heard(st);
  heard(p);
  senders_.erase(self_);
}

bool Rogue::claims_short() const {
  core::VehicleId next = 0;  // the lowest id no claim covers yet
  for (const auto& [first, last] : claims_) {
    if (first > next) break;
    next = std::max<core::VehicleId>(next, static_cast<core::VehicleId>(last + 1));
  }
  return next < run_.vehicle_capacity || !stations_claimed_;
}

bool Rogue::hears_less_than_run() const {
  // Participants decide ticks whose Tick never came here: the world has not matched it.
  if (newest_ < 0) return newest_decided_ >= 0;
  if (claims_short()) return true;
  if (newest_ < 1) return false;
  const auto short_of = [this](const auto& expected_by_tick, const auto& heard_by_tick) {
    const auto expected = expected_by_tick.find(newest_);
    if (expected == expected_by_tick.end()) return false;
    const auto heard = heard_by_tick.find(newest_ - 1);
    return (heard == heard_by_tick.end() ? 0 : heard->second.size()) < expected->second;
  };
  return short_of(expected_states_, states_heard_) || short_of(expected_statuses_, statuses_heard_);
}

void Rogue::attack_blind(core::Tick k, transport::Role role) {
  // A run id and vehicle ids the rogue has to guess; the seed marks its own RunConfig.
  const std::uint64_t guessed_run = random_();
  if (kTopic<core::RunConfig>.written_by(role)) {
    core::RunConfig config;
    config.run_id = guessed_run;
    config.seed = kForged;
    config.yard_name = "forged";
    send("blind", config);
  }
  if (kTopic<core::TickMessage>.written_by(role)) {
    send("blind", core::TickMessage{k, 0, 0, 0, 0, false, guessed_run, {}, {}});
  }
  if (kTopic<core::Arrival>.written_by(role)) {
    send("blind", core::Arrival{static_cast<core::VehicleId>(k % 8), k, 10, 5'000'000, guessed_run});
  }
  if (kTopic<core::VehicleState>.written_by(role)) {
    core::VehicleState state;
    state.vehicle = static_cast<core::VehicleId>(k % 8);
    state.tick = k;
    state.cell = yard_.entrance();
    state.run_id = guessed_run;
    state.plan_hash = kForged;
    send("blind", state);
  }
  if (kTopic<core::ParticipantStatus>.written_by(role)) {
    core::ParticipantStatus claim;
    claim.name = "vehicles 0-9";
    claim.role = core::ParticipantRole::vehicles;
    claim.last_vehicle = 9;
    claim.tick = k;
    claim.run_id = guessed_run;
    send("blind", claim);
  }
}

core::Cell Rogue::far_road_cell(core::Cell from) {
  for (int attempt = 0; attempt < 10'000; ++attempt) {
    const core::Cell c{static_cast<std::int16_t>(random_() % static_cast<std::uint64_t>(yard_.width())),
                       static_cast<std::int16_t>(random_() % static_cast<std::uint64_t>(yard_.height()))};
    if (yard_.drivable(c) && std::abs(c.x - from.x) + std::abs(c.y - from.y) > 3) return c;
  }
  return yard_.exit();
}

core::Cell Rogue::blocked_cell() const {
  for (int i = 0; i < yard_.cell_count(); ++i) {
    if (yard_.kind(yard_.cell(i)) == core::CellKind::blocked) return yard_.cell(i);
  }
  return core::Cell{0, 0};
}

bool Rogue::attack() {
  if (!joined_ || newest_ < 0) return false;
  // A victim on the road, whose state of the tick before every receiver holds.
  const core::VehicleState* victim = nullptr;
  for (const auto& [id, s] : latest_) {
    if (core::is_on_road(s) && s.tick == newest_ - 1) victim = &s;
  }
  if (victim == nullptr) return false;
  const core::Tick k = newest_;
  auto forged = [&] {
    core::VehicleState s = *victim;
    s.tick = k;
    s.plan_hash = kForged;
    return s;
  };

  auto teleport = forged();
  teleport.cell = far_road_cell(victim->cell);
  teleport.path.clear();
  send("teleport", teleport);

  auto impostor = forged();  // plausible: stays where it is, under the victim's id
  impostor.path.clear();
  send("impersonation", impostor);

  auto garbage = forged();
  garbage.path.clear();
  for (int i = 0; i < 20; ++i) garbage.path.push_back(far_road_cell(victim->cell));
  send("garbage path", garbage);

  auto wrong_run = forged();
  wrong_run.run_id = run_.run_id + 1;
  send("wrong run", wrong_run);
  auto other_run = run_;
  other_run.run_id = run_.run_id + 1;
  other_run.seed = run_.seed + 1;
  send("wrong run", other_run);
  core::TickMessage stale_tick{k + 1, 0, 0, 0, 0, false, run_.run_id + 1, {}, {}};
  send("wrong run", stale_tick);

  auto future = forged();
  future.tick = k + 50;
  send("future", future);
  send("future", core::TickMessage{k + 50, 0, 0, 0, 0, true, run_.run_id, {}, {}});

  // Plausible in every field, but yardsim is not who sends it.
  send("forged yardsim", core::TickMessage{k + 1, 0, 0, 0, 0, true, run_.run_id, {}, {}});
  send("forged yardsim", core::Arrival{victim->vehicle, k + 1, 10, 5'000'000, run_.run_id});

  auto unknown = forged();
  unknown.vehicle = run_.vehicle_capacity + 7;
  send("unknown vehicle", unknown);

  auto off_grid = forged();
  off_grid.cell = core::Cell{9999, 9999};
  send("off grid", off_grid);

  auto not_road = forged();
  not_road.cell = blocked_cell();
  send("not road", not_road);

  auto unknown_station = forged();
  unknown_station.assignment = 200;
  send("unknown station", unknown_station);

  auto out_of_range = forged();
  out_of_range.status = static_cast<core::VehicleStatus>(42);
  out_of_range.trust_micro = -5;
  send("out of range", out_of_range);

  // A station status with room for everyone, from a participant that is no station host.
  core::StationStatus station;
  station.station = 0;
  station.tick = k;
  station.capacity = static_cast<std::uint16_t>(yard_.station(0).capacity);
  station.admitted.push_back({victim->vehicle, 0});
  station.run_id = run_.run_id;
  send("forged station", station);

  core::ParticipantStatus claim;
  claim.name = "vehicles 0-9";
  claim.role = core::ParticipantRole::vehicles;
  claim.first_vehicle = 0;
  claim.last_vehicle = 9;
  claim.tick = k;
  claim.run_id = run_.run_id;
  send("claim", claim);
  claim.name = "stations";
  claim.role = core::ParticipantRole::stations;
  send("claim", claim);
  return true;
}

}  // namespace yard::testing
