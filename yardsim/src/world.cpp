#include "yard/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "station_watch.hpp"
#include "world_metrics.hpp"
#include "yard/core/station_rules.hpp"
#include "yard/sim/random.hpp"

namespace yard::sim {
namespace {

/// Whether a vehicle still counts for the end of the run. One that failed inspection is out
/// of the circuit once it is off the road: parked for good, or waiting in its inspection bay
/// for a parking bay that vehicles failed before it may hold for the rest of the run.
bool still_in_circuit(const core::VehicleState& v) {
  if (v.status == core::VehicleStatus::failed_inspection) return false;
  return !(v.failed_inspection && core::is_inside(v));
}

}  // namespace

void check_task_times(const TaskTimeChoices& c) {
  if (!(c.charge_max_minutes >= 1.0)) {
    throw std::invalid_argument("[yard::sim::check_task_times] charge maximum " + std::to_string(c.charge_max_minutes) +
                                " min: needs at least 1 minute");
  }
  if (!(c.parking_dwell_minutes >= 0.0)) {
    throw std::invalid_argument("[yard::sim::check_task_times] parking dwell " +
                                std::to_string(c.parking_dwell_minutes) + " min: must not be negative");
  }
}

ServiceTime service_time(core::StationKind kind, const TaskTimeChoices& choices) {
  const double mean =
      kind == core::StationKind::parking ? choices.parking_dwell_minutes : core::mean_service_minutes(kind);
  return {mean, kind == core::StationKind::charging ? 30.0 : 2.0};
}

std::vector<core::Arrival> arrival_schedule(const WorldConfig& config) {
  check_task_times(config.task_times);
  std::vector<core::Arrival> schedule;
  if (config.demand == 0) return schedule;
  Random arrivals(config.seed, Stream::arrivals);
  const double window_s = core::seconds_from_ticks(config.window_ticks);
  const double mean_gap_s = window_s / static_cast<double>(config.demand);
  double t = 0.0;
  while (true) {
    t += arrivals.exponential(mean_gap_s);
    if (t >= window_s) break;
    core::Arrival a;
    a.vehicle = static_cast<core::VehicleId>(schedule.size());
    a.tick = std::min<core::Tick>(static_cast<core::Tick>(t * 1000.0 / static_cast<double>(core::kTickMilliseconds)),
                                  config.window_ticks - 1);
    Random attributes(config.seed, Stream::vehicle_attributes, a.vehicle);
    const double charge_minutes = attributes.truncated_normal(60.0, 30.0, 0.0, config.task_times.charge_max_minutes);
    a.charge_need = core::ticks_from_seconds(charge_minutes * 60.0);
    a.trust_micro = static_cast<std::int32_t>(attributes.uniform_int(0, 10'000'000));
    schedule.push_back(a);
  }
  return schedule;
}

World::World(const core::Yard& yard, transport::Bus& bus, WorldConfig config, TraceWriter* trace)
    : yard_(yard),
      bus_(bus),
      config_(config),
      trace_(trace),
      schedule_(arrival_schedule(config)),
      vehicles_(schedule_.size()),
      inbox_(bus, yard, run_config(), config.participants) {
  summary_.yard = yard.name();
  summary_.demand = config.demand;
  summary_.policy = config.policy;
  summary_.model = config.model;
  summary_.seed = config.seed;
  summary_.policy_hash = config.policy_hash;
  summary_.bottleneck = core::bottleneck_kind(yard);
  metrics_ = std::make_unique<WorldMetrics>(yard, summary_.bottleneck);
  run_id_ = run_config().run_id;
  if (config_.paced) stations_ = std::make_unique<StationWatch>(yard, config_.station_stop_ticks);
}

World::~World() = default;

core::RunConfig World::run_config() const {
  core::RunConfig c;
  c.run_id = config_.seed ^ (yard_.hash() * 31) ^ (static_cast<std::uint64_t>(config_.demand) << 48) ^
             static_cast<std::uint64_t>(config_.policy) ^ (static_cast<std::uint64_t>(config_.model) << 40);
  c.yard_name = yard_.name();
  c.yard_hash = yard_.hash();
  c.seed = config_.seed;
  c.policy = config_.policy;
  c.demand = config_.demand;
  c.window_ticks = config_.window_ticks;
  c.vehicle_capacity = vehicle_capacity();
  c.paced = config_.paced;
  c.policy_hash = config_.policy_hash;
  c.model = config_.model;
  c.open_roster = config_.open_roster;
  return c;
}

void World::start() {
  bus_.publish(run_config());
  if (trace_ != nullptr) trace_->header(yard_, config_.seed, config_.policy, config_.model, config_.demand);
}

void World::begin_tick(core::Tick k) {
  if (k == 0) {
    for (const auto& [name, host] : inbox_.hosts()) founding_hosts_.push_back(name);
  }
  sent_ = SentEvents{};
  core::TickMessage& tick = sent_.tick;
  tick.tick = k;
  tick.run_id = run_id_;
  inbox_.saw_tick(k);
  // Paced, whatever came in since the last look decides who is stale: a state or status that
  // arrived while the world waited for the clock is in time.
  if (config_.paced) take_samples();
  while (next_arrival_ < schedule_.size() && schedule_[next_arrival_].tick == k) {
    auto& a = schedule_[next_arrival_++];
    a.run_id = run_id_;
    bus_.publish(a);
    sent_.arrivals.push_back(a);
    auto& v = vehicles_[a.vehicle];
    v.arrived = true;
    v.active = true;
    ++summary_.arrivals;
    ++tick.arrivals;
    metrics_->arrived(k);
  }
  for (std::size_t id = 0; id < vehicles_.size(); ++id) {
    auto& v = vehicles_[id];
    // Earlier than k only when the tick it began in was checked late (paced runs).
    if (!v.active || v.task_end < 0 || v.task_end > k) continue;
    const auto vehicle = static_cast<core::VehicleId>(id);
    sent_.completions.push_back(core::TaskCompletion{vehicle, v.task_station, k, run_id_});
    bus_.publish(sent_.completions.back());
    ++tick.completions;
    // Traced with the tick's states, which a paced run may check only later: in tick order.
    if (trace_ != nullptr) task_ends_.push_back({k, vehicle, v.task_station});
    if (yard_.station(v.task_station).kind == core::StationKind::inspection) {
      Random draw(config_.seed, Stream::inspection_failure, vehicle);
      if (draw.uniform() < config_.inspection_failure_rate) {
        sent_.failures.push_back(core::InspectionFailure{vehicle, v.task_station, k, run_id_});
        bus_.publish(sent_.failures.back());
        ++tick.failures;
        ++summary_.failed_inspections;
      }
    }
    v.task_end = -1;
    v.completions_due.push_back(sent_.completions.back());
    if (!sent_.failures.empty() && sent_.failures.back().vehicle == vehicle) {
      v.failures_due.push_back(sent_.failures.back());
    }
    // Its agent is gone, so the world keeps its state: the task has ended all the same, and a
    // restarted host must know it (see stop_silent).
    if (v.stopped) bus_.publish(held_state(vehicle, k));
  }
  // In lockstep tick k-1 is complete here. When it is not (paced), whoever has not been
  // heard from in time is stale for everyone alike.
  std::uint32_t expected = 0;
  const auto heard = received_.find(k - 1);
  for (std::size_t id = 0; id < vehicles_.size() && k > 0; ++id) {
    const auto vehicle = static_cast<core::VehicleId>(id);
    if (!expected_at(vehicle, k - 1)) continue;
    ++expected;
    const bool missing = processed_ < k - 1 ? heard == received_.end() || heard->second.count(vehicle) == 0U
                                            : vehicles_[id].stopped;  // held by the world, not heard
    if (missing) tick.stale.push_back(vehicle);
  }
  summary_.stale_vehicle_ticks += tick.stale.size();
  tick.vehicles_expected = expected;
  if (stations_) {
    auto opened = stations_->open_tick(k);
    tick.stale_stations = std::move(opened.stale);
    summary_.stale_station_ticks += tick.stale_stations.size();
    summary_.stopped_stations += opened.stopped;
    summary_.recovered_stations += opened.recovered;
    for (auto& line : opened.incidents) summary_.incidents.push_back(std::move(line));
    for (auto& held : opened.held) {
      held.run_id = run_id_;
      bus_.publish(held);
    }
  }
  bus_.flush();  // the states held for stopped hosts go before the Tick that counts on them
  bus_.publish(tick);
  if (config_.paced) {
    recent_.push_back(sent_);
    if (recent_.size() > kRecentTicks) recent_.pop_front();
  }
}

bool World::outage() const {
  if (!config_.paced) return false;
  if (stations_ != nullptr && stations_->any_stopped()) return true;
  return std::any_of(vehicles_.begin(), vehicles_.end(), [](const Vehicle& v) { return v.active && v.stopped; });
}

void World::resend() {
  // A host that lost RunConfig (transient-local only helps one that joins later) has joined
  // nothing and holds every sample of the run: without this it would wait for good.
  bus_.publish(run_config());
  publish_events_again(sent_);
  bus_.publish(sent_.tick);
}

void World::publish_events_again(const SentEvents& events) {
  for (const auto& a : events.arrivals) bus_.publish(a);
  for (const auto& c : events.completions) bus_.publish(c);
  for (const auto& f : events.failures) bus_.publish(f);
}

bool World::all_finished() {
  inbox_.poll_hosts();
  summary_.rejected = inbox_.rejections();
  const auto& hosts = inbox_.hosts();
  return std::all_of(hosts.begin(), hosts.end(), [this](const auto& entry) {
    return entry.second.tick >= sent_.tick.tick || host_gone(entry.second);
  });
}

void World::start_task(core::Tick k, const core::VehicleState& state, Vehicle& record) {
  const auto& station = yard_.station(state.station);
  if (trace_ != nullptr) trace_->task(yard_, k, state.vehicle, state.station, true);
  record.task_station = state.station;
  if (station.kind == core::StationKind::parking && state.failed_inspection) {
    record.task_end = -1;  // stays for the rest of the run
    return;
  }
  core::Tick duration = 0;
  if (station.kind == core::StationKind::charging) {
    duration = schedule_[state.vehicle].charge_need;
  } else {
    const ServiceTime st = service_time(station.kind, config_.task_times);
    const std::uint64_t visit = station.kind == core::StationKind::parking ? record.parking_visits++ : 0;
    Random draw(config_.seed, Stream::service, state.vehicle,
                static_cast<std::uint64_t>(station.kind) * 1'000'003ULL + visit);
    duration = core::ticks_from_seconds(draw.truncated_normal(st.mean_minutes, st.sd_minutes, 0.0, 1e9) * 60.0);
  }
  record.task_end = k + std::max<core::Tick>(duration, 1);
}

void World::fail(core::Tick k, RunResult result, std::string cause) {
  if (over_) return;
  over_ = true;
  summary_.result = result;
  summary_.failure_tick = k;
  summary_.cause = std::move(cause);
}

void World::check_vehicle(core::Tick k, const core::VehicleState& s, Vehicle& record) {
  const bool on_road_now = core::is_on_road(s);
  if (record.has_last) {
    const auto& prev = record.last;
    const bool on_road_before = core::is_on_road(prev);
    if (!core::legal_step(yard_, prev, s)) ++summary_.illegal_moves;
    if ((on_road_before && on_road_now && prev.cell != s.cell) || (core::is_inside(prev) && on_road_now)) {
      summary_.distance_m += core::kCellMeters;
      last_road_move_ = k;
    } else if (prev.status == core::VehicleStatus::waiting_outside && on_road_now) {
      if (k > schedule_[s.vehicle].tick + 1) ++summary_.waited_outside;
      last_road_move_ = k;
    }
    const bool new_task = core::is_inside(s) && (!core::is_inside(prev) || prev.station != s.station);
    if (new_task) start_task(k, s, record);
    if (trace_ != nullptr && (prev.cell != s.cell || prev.status != s.status || prev.station != s.station)) {
      trace_->vehicle(yard_, k, s);
    }
  } else {
    // A new vehicle waits outside or, when the entrance is free, drives straight onto it.
    if (!core::legal_first_state(yard_, s)) ++summary_.illegal_moves;
    if (on_road_now && s.cell == yard_.entrance()) last_road_move_ = k;
    if (trace_ != nullptr) trace_->vehicle(yard_, k, s);
  }
  if (s.status == core::VehicleStatus::exited) {
    record.active = false;
    record.exit_tick = k;
    ++summary_.exited;
    if (k < config_.window_ticks) ++summary_.exited_in_window;
    metrics_->exited(k, schedule_[s.vehicle].tick);
  }
  if (s.status == core::VehicleStatus::stranded) fail(k, RunResult::facility_failure, stranded_cause(yard_, s));
  record.last = s;
  record.has_last = true;
  // Whoever decided this state applied the events of its tick and before.
  std::erase_if(record.completions_due, [k](const auto& e) { return e.tick <= k; });
  std::erase_if(record.failures_due, [k](const auto& e) { return e.tick <= k; });
}

bool World::end_tick(core::Tick k) {
  const auto over = try_end_tick(k);
  if (!over) {
    throw std::runtime_error("[yard::sim::World::end_tick] tick " + std::to_string(k) + ": no state from vehicle(s) " +
                             missing_states(k));
  }
  return *over;
}

void World::take_samples() {
  std::vector<core::VehicleState> arrived;
  std::vector<core::StationStatus> statuses;
  // Only paced runs list late stations; in lockstep every host waits for every status.
  inbox_.poll(arrived, stations_ ? &statuses : nullptr);
  for (auto& s : arrived) {
    if (!vehicles_[s.vehicle].arrived) {
      inbox_.reject(transport::Rejection::unknown_vehicle,
                    "VehicleState of vehicle " + std::to_string(s.vehicle) + ", which has not arrived");
      continue;
    }
    if (s.tick <= processed_) {  // a copy sent again after a stall, or a late one
      // A stopped vehicle whose host is alive but behind: its ticks were checked as held
      // without it, and always would be unless the world waits for it again.
      auto& v = vehicles_[s.vehicle];
      if (v.stopped && s.tick >= v.stopped_at) {
        v.stopped = false;
        ++summary_.recovered_vehicles;
        summary_.incidents.push_back("tick " + std::to_string(processed_ + 1) + ": stopped vehicle " +
                                     std::to_string(s.vehicle) + " heard from again (its host was behind)");
      }
      continue;
    }
    received_[s.tick][s.vehicle] = std::move(s);
  }
  for (const auto& status : statuses) stations_->take(status);
  summary_.rejected = inbox_.rejections();
}

std::optional<bool> World::try_end_tick(core::Tick k) {
  take_samples();
  while (!over_ && processed_ < k && complete(processed_ + 1)) {
    ++processed_;
    if (end_one_tick(processed_)) over_tick_ = processed_;
  }
  if (over_) return true;
  if (processed_ < k) return std::nullopt;
  return false;
}

bool World::complete(core::Tick t) const {
  if (!config_.paced) {
    // Every host must have decided tick t, those without vehicles yet included, or a host
    // that falls behind would miss samples that history no longer holds. With an open roster,
    // every host there from the start: a newcomer skips what it missed until its vehicle comes.
    if (!config_.open_roster && inbox_.hosts_done(t) < config_.participants) return false;
    if (config_.open_roster && !founding_hosts_done(t)) return false;
  }
  const auto it = received_.find(t);
  for (std::size_t id = 0; id < vehicles_.size(); ++id) {
    const auto vehicle = static_cast<core::VehicleId>(id);
    if (vehicles_[id].stopped) continue;  // held still where it was unless heard from
    if (expected_at(vehicle, t) && (it == received_.end() || it->second.count(vehicle) == 0U)) return false;
  }
  return true;
}

bool World::end_one_tick(core::Tick k) {
  while (!task_ends_.empty() && task_ends_.front().tick <= k) {
    const auto& end = task_ends_.front();
    trace_->task(yard_, end.tick, end.vehicle, end.station, false);
    task_ends_.pop_front();
  }
  auto& at_k = received_[k];
  std::vector<core::VehicleId> recovered;
  for (std::size_t id = 0; id < vehicles_.size(); ++id) {
    const auto vehicle = static_cast<core::VehicleId>(id);
    auto& v = vehicles_[id];
    if (!v.stopped || !expected_at(vehicle, k)) continue;
    if (at_k.count(vehicle) != 0U) {
      v.stopped = false;
      recovered.push_back(vehicle);
    } else {
      at_k.emplace(vehicle, held_state(vehicle, k));
    }
  }
  if (!recovered.empty()) {
    summary_.recovered_vehicles += static_cast<std::uint32_t>(recovered.size());
    summary_.incidents.push_back("tick " + std::to_string(k) + ": " + std::to_string(recovered.size()) +
                                 " stopped vehicle(s) heard from again, from vehicle " +
                                 std::to_string(recovered.front()) + " on");
  }
  std::vector<core::VehicleState> states;
  states.reserve(at_k.size());
  for (auto& [id, s] : at_k) states.push_back(std::move(s));
  received_.erase(received_.begin(), received_.upper_bound(k));
  const auto nobody = static_cast<core::VehicleId>(-1);
  const auto cells = static_cast<std::size_t>(yard_.cell_count());
  std::vector<core::VehicleId> road_before(cells, nobody);
  std::vector<core::VehicleId> road_now(cells, nobody);
  std::vector<core::Cell> cell_before(states.size(), core::kOffRoad);
  std::vector<const core::VehicleState*> previous(states.size(), nullptr);
  std::vector<int> inside(yard_.stations().size(), 0);
  bool any_on_road = false;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    if (s.vehicle >= vehicles_.size() || !vehicles_[s.vehicle].arrived) {
      throw std::runtime_error("[yard::sim::World::end_tick] state from vehicle " + std::to_string(s.vehicle) +
                               " that never arrived");
    }
    const auto& record = vehicles_[s.vehicle];
    if (record.has_last) previous[i] = &record.last;
    if (record.has_last && core::is_on_road(record.last) && yard_.contains(record.last.cell)) {
      cell_before[i] = record.last.cell;
      road_before[static_cast<std::size_t>(yard_.index(record.last.cell))] = s.vehicle;
    }
    if (core::is_inside(s) && s.station < inside.size()) ++inside[s.station];
  }
  metrics_->tick(k, states, previous, inside);  // before check_vehicle moves `previous` on
  for (const auto& s : states) {
    check_vehicle(k, s, vehicles_[s.vehicle]);
    if (core::is_on_road(s) && yard_.contains(s.cell)) {
      any_on_road = true;
      auto& slot = road_now[static_cast<std::size_t>(yard_.index(s.cell))];
      if (slot != nobody) ++summary_.collisions;
      slot = s.vehicle;
    }
  }
  // A swap: vehicle a drove p -> q while b drove q -> p. Counted once, from the lower id.
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    if (!cell_before[i].on_grid() || !core::is_on_road(s) || cell_before[i] == s.cell) continue;
    const core::VehicleId other = road_before[static_cast<std::size_t>(yard_.index(s.cell))];
    if (other == nobody || other <= s.vehicle) continue;
    if (road_now[static_cast<std::size_t>(yard_.index(cell_before[i]))] == other) ++summary_.collisions;
  }
  for (std::size_t i = 0; i < inside.size(); ++i) {
    const auto& station = yard_.station(static_cast<core::StationId>(i));
    if (inside[i] > station.capacity) ++summary_.capacity_violations;
  }
  // While a host is silent its stopped vehicles or stations hold others up: the road is
  // waiting for the host, not locked by the plan, so the clock starts once it is back.
  if (!any_on_road || outage()) last_road_move_ = k;
  if (any_on_road && k - last_road_move_ >= config_.gridlock_ticks) {
    fail(k, RunResult::gridlock, road_gridlock_cause(config_.gridlock_ticks));
  }
  const bool all_arrived = next_arrival_ == schedule_.size() && k >= config_.window_ticks - 1;
  bool anyone_left = false;
  for (const auto& v : vehicles_) anyone_left = anyone_left || (v.active && still_in_circuit(v.last));
  if (!over_ && all_arrived && !anyone_left) over_ = true;
  if (!over_ && !config_.drain && k >= config_.window_ticks - 1) over_ = true;
  // A drain that still lets vehicles out is slow, not stuck: only one in which nobody has
  // left for the whole limit is a gridlock (vehicles holding bays, waiting on each other).
  const core::Tick quiet_since = std::max(config_.window_ticks, metrics_->last_exit());
  if (!over_ && k - quiet_since >= config_.drain_limit_ticks) {
    fail(k, RunResult::gridlock, drain_gridlock_cause(config_.drain_limit_ticks));
  }
  return over_;
}

void World::finish(core::Tick k) {
  sent_ = SentEvents{};
  sent_.tick.tick = k + 1;
  sent_.tick.final_tick = true;
  sent_.tick.run_id = run_id_;
  bus_.publish(sent_.tick);
  summary_.end_tick = over_tick_ >= 0 ? over_tick_ : k;
  metrics_->finish(summary_, config_.window_ticks);
  if (trace_ != nullptr) trace_->end(summary_);
}

}  // namespace yard::sim
