#include "yard/view/timeline.hpp"

#include <algorithm>
#include <stdexcept>

namespace yard::view {
namespace {

bool same_place(const VehicleChange& a, const VehicleChange& b) {
  return a.cell == b.cell && a.status == b.status && a.station == b.station;
}

/// The vehicle's change in force at tick t, or null when it has not arrived by then.
const VehicleChange* change_at(const std::vector<VehicleChange>& changes, core::Tick t) {
  const auto after = std::upper_bound(changes.begin(), changes.end(), t,
                                      [](core::Tick tick, const VehicleChange& c) { return tick < c.t; });
  return after == changes.begin() ? nullptr : &*(after - 1);
}

}  // namespace

Timeline::Timeline(core::Yard yard, RunInfo info)
    : yard_(std::move(yard)), info_(std::move(info)), bay_station_(static_cast<std::size_t>(yard_.cell_count()), -1) {
  for (std::size_t id = 0; id < yard_.stations().size(); ++id) {
    for (core::Cell bay : yard_.stations()[id].bays)
      bay_station_[static_cast<std::size_t>(yard_.index(bay))] = static_cast<int>(id);
  }
}

bool Timeline::record(core::VehicleId vehicle, const VehicleChange& change) {
  const std::lock_guard lock(mutex_);
  if (vehicle >= changes_.size()) changes_.resize(static_cast<std::size_t>(vehicle) + 1);
  auto& changes = changes_[vehicle];
  if (!changes.empty()) {
    if (change.t <= changes.back().t) return false;
    if (same_place(changes.back(), change)) return true;
  }
  changes.push_back(change);
  return true;
}

void Timeline::set_paths(core::Tick t, std::map<core::VehicleId, std::vector<core::Cell>> paths) {
  const std::lock_guard lock(mutex_);
  paths_ = std::move(paths);
  paths_tick_ = t;
}

void Timeline::reached(core::Tick t) {
  const std::lock_guard lock(mutex_);
  if (first_ < 0) first_ = t;
  newest_ = std::max(newest_, t);
}

void Timeline::finish(core::Tick t, RunOutcome outcome) {
  const std::lock_guard lock(mutex_);
  if (first_ < 0) first_ = t;
  newest_ = std::max(newest_, t);
  outcome_ = std::make_pair(t, std::move(outcome));
}

core::Tick Timeline::first() const {
  const std::lock_guard lock(mutex_);
  return first_;
}

core::Tick Timeline::newest() const {
  const std::lock_guard lock(mutex_);
  return newest_;
}

std::optional<std::pair<core::Tick, RunOutcome>> Timeline::outcome() const {
  const std::lock_guard lock(mutex_);
  return outcome_;
}

std::size_t Timeline::vehicle_count() const {
  const std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(changes_.begin(), changes_.end(), [](const auto& c) { return !c.empty(); }));
}

YardState Timeline::state_at(core::Tick t) const {
  const std::lock_guard lock(mutex_);
  if (first_ < 0 || t < first_ || t > newest_) {
    throw std::out_of_range(first_ < 0 ? "no tick of the run has been seen yet"
                                       : "tick " + std::to_string(t) + " is not held: ticks " + std::to_string(first_) +
                                             " to " + std::to_string(newest_) + " are");
  }
  YardState state = state_locked(t);
  if (outcome_ && outcome_->second.failure && *outcome_->second.failure <= t) {
    state.failure = outcome_->second;
    state.failure_cells = failure_cells(t == *state.failure->failure ? state : state_locked(*state.failure->failure));
  }
  return state;
}

YardState Timeline::state_locked(core::Tick t) const {
  YardState state;
  state.t = t;
  state.stations.resize(yard_.stations().size());
  for (std::size_t id = 0; id < state.stations.size(); ++id)
    state.stations[id].station = static_cast<core::StationId>(id);
  for (std::size_t id = 0; id < changes_.size(); ++id) {
    const VehicleChange* now = change_at(changes_[id], t);
    if (now == nullptr) continue;
    VehicleView v;
    v.vehicle = static_cast<core::VehicleId>(id);
    v.now = *now;
    if (t == paths_tick_) {
      if (const auto it = paths_.find(v.vehicle); it != paths_.end()) v.path = it->second;
    }
    ++state.arrivals;
    if (now->status == core::VehicleStatus::exited) ++state.exited;
    // In a bay of its station: in_station, parked, failed_inspection, or stranded inside.
    if (now->cell.on_grid() && yard_.contains(now->cell)) {
      const int bay_of = bay_station_[static_cast<std::size_t>(yard_.index(now->cell))];
      if (bay_of >= 0 && static_cast<core::StationId>(bay_of) == now->station) {
        state.stations[now->station].occupants.push_back(v.vehicle);
      }
    }
    state.vehicles.push_back(std::move(v));
  }
  const double hours = core::seconds_from_ticks(t) / 3600.0;
  state.throughput_per_hour = hours > 0.0 ? static_cast<double>(state.exited) / hours : 0.0;
  return state;
}

std::vector<core::Cell> Timeline::failure_cells(const YardState& at_failure) const {
  std::vector<core::Cell> cells;
  const bool gridlock = outcome_->second.result == "gridlock";
  for (const auto& v : at_failure.vehicles) {
    const auto status = v.now.status;
    if (gridlock && (status == core::VehicleStatus::driving || status == core::VehicleStatus::at_gate)) {
      cells.push_back(v.now.cell);
    } else if (!gridlock && status == core::VehicleStatus::stranded) {
      // A vehicle stranded outside stands for the entrance it could not leave.
      cells.push_back(v.now.cell.on_grid() ? v.now.cell : yard_.entrance());
    }
  }
  return cells;
}

}  // namespace yard::view
