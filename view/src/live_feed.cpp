#include "yard/view/live_feed.hpp"

#include "yard/sim/trace.hpp"
#include "yard/sim/world.hpp"

namespace yard::view {
namespace {

bool on_road(core::VehicleStatus s) {
  return s == core::VehicleStatus::driving || s == core::VehicleStatus::at_gate;
}

bool still_in_yard(core::VehicleStatus s) {
  return s != core::VehicleStatus::exited && s != core::VehicleStatus::failed_inspection;
}

RunInfo run_info(const core::RunConfig& run) {
  RunInfo info;
  info.seed = run.seed;
  info.policy = core::to_string(run.policy);
  info.demand = run.demand;
  return info;
}

}  // namespace

LiveFeed::LiveFeed(transport::Bus& bus, const transport::Received<core::RunConfig>& run, core::Yard yard)
    : bus_(bus),
      run_(run.sample),
      timeline_(std::make_unique<Timeline>(std::move(yard), run_info(run.sample))),
      inbox_(bus, timeline_->yard()) {
  inbox_.join(run);
  inbox_.read_from_outside();
  inbox_.on_rejection = [this](const std::string& line) {
    if (on_rejection) on_rejection(line);
  };
  last_.resize(run.sample.vehicle_capacity);
}

bool LiveFeed::has_every_state(core::Tick k) const {
  const auto next = inbox_.tick(k + 1);
  if (!next) return false;
  const std::size_t stale = next->stale.size();
  const std::size_t expected = next->vehicles_expected > stale ? next->vehicles_expected - stale : 0;
  return inbox_.vehicle_state_count(k) >= expected;
}

bool LiveFeed::has_every_status(core::Tick k) const {
  const auto next = inbox_.tick(k + 1);
  if (!next) return false;
  const std::size_t stations = timeline_->yard().stations().size();
  const std::size_t stale = std::min(next->stale_stations.size(), stations);
  return inbox_.station_status_count(k) >= stations - stale;
}

bool LiveFeed::complete(core::Tick k) const {
  if (has_every_state(k)) return true;
  const auto opened = opened_.find(k + 1);
  return opened != opened_.end() && std::chrono::steady_clock::now() - opened->second >= kGiveUpAfter;
}

void LiveFeed::record(core::Tick k, bool keep_paths) {
  std::map<core::VehicleId, std::vector<core::Cell>> paths;
  for (const auto& s : inbox_.vehicle_states(k)) {
    if (s.vehicle >= last_.size()) continue;
    const VehicleChange change{k, s.cell.on_grid() ? s.cell : core::kOffRoad, s.status, s.station};
    auto& last = last_[s.vehicle];
    const bool moved_on_road = last && on_road(change.status) && (last->cell != change.cell || !on_road(last->status));
    if (moved_on_road || (!last && on_road(change.status))) last_road_move_ = k;
    if (s.status == core::VehicleStatus::stranded && !stranded_) {
      stranded_ = std::make_pair(k, sim::stranded_cause(timeline_->yard(), s));
    }
    if (timeline_->record(s.vehicle, change)) last = change;
    if (keep_paths && !s.path.empty()) paths.emplace(s.vehicle, s.path);
  }
  if (keep_paths) timeline_->set_paths(k, std::move(paths));
  timeline_->reached(k);
}

void LiveFeed::finish(core::Tick end) {
  RunOutcome outcome;
  bool anyone_left = false;
  for (const auto& last : last_) anyone_left = anyone_left || (last && still_in_yard(last->status));
  const sim::WorldConfig defaults;
  if (stranded_) {
    outcome = {"facility_failure", stranded_->first, stranded_->second};
  } else if (anyone_left && end >= run_.window_ticks) {
    // The world ends a run with vehicles inside after its window only when it gridlocked.
    const bool road = end - last_road_move_ >= defaults.gridlock_ticks;
    outcome = {"gridlock", end,
               road ? sim::road_gridlock_cause(defaults.gridlock_ticks)
                    : sim::drain_gridlock_cause(defaults.drain_limit_ticks)};
  } else {
    outcome.result = "completed";
  }
  timeline_->finish(end, std::move(outcome));
  over_ = true;
}

bool LiveFeed::poll() {
  if (over_) return true;
  inbox_.poll();
  if (next_ < 0) {
    // The first Tick heard: the view may join a run under way.
    const auto first = inbox_.first_tick();
    if (!first) {
      if (watch_.check_heard(bus_, hears_less_than_run()) && on_rejoin) on_rejoin(watch_.note());
      return false;
    }
    next_ = *first;
    newest_tick_ = *first;
  }
  // A Tick that never reaches the view (a reader that fell too far behind its writers' history)
  // leaves a gap that the ticks after it close once they have waited kGiveUpAfter.
  const auto now = std::chrono::steady_clock::now();
  const core::Tick newest = inbox_.newest_tick().value_or(newest_tick_);
  for (core::Tick k = newest_tick_; k <= newest; ++k) {
    opened_.emplace(k, now);
    if (const auto t = inbox_.tick(k); t && t->final_tick) final_tick_ = k;
  }
  newest_tick_ = std::max(newest_tick_, newest);
  while (next_ < newest_tick_ && complete(next_)) {
    // Only the newest tick's paths are shown: those of the ticks before it in this batch
    // would be replaced at once.
    const bool every_state = has_every_state(next_);
    if (!every_state) ++incomplete_ticks_;
    // A participant that never matched the view leaves a gap in one topic or the other: the
    // stations host in the statuses alone.
    last_recorded_incomplete_ = !every_state || !has_every_status(next_);
    record(next_, next_ + 1 == newest_tick_ || !complete(next_ + 1));
    inbox_.forget_before(next_);
    opened_.erase(next_);
    ++next_;
  }
  if (final_tick_ && next_ >= *final_tick_) finish(*final_tick_ - 1);
  if (!over_ && watch_.check_heard(bus_, hears_less_than_run()) && on_rejoin) on_rejoin(watch_.note());
  return over_;
}

}  // namespace yard::view
