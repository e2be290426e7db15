#include "yard/agent/vehicle_host.hpp"

#include <algorithm>

#include <stdexcept>
#include "yard/core/adaptive.hpp"

namespace yard::agent {
namespace {

bool plans_jointly(core::PolicyKind policy) {
  return policy != core::PolicyKind::isolated;
}

core::OrchestratedConfig planner_config(const PolicyOptions& options) {
  core::OrchestratedConfig config = options.orchestrated;
  config.meter_entrance = options.policy == core::PolicyKind::orchestrated_metered;
  config.model = options.model;
  config.peak_end = options.window_ticks;
  return config;
}

/// The joint plan of tick snapshot.tick under a policy that plans jointly.
core::TickPlan joint_plan(const core::Yard& yard, const PolicyOptions& options, const core::Snapshot& snapshot) {
  if (options.policy == core::PolicyKind::adaptive) {
    return core::plan_adaptive_tick(yard, planner_config(options), snapshot);
  }
  return core::plan_tick(yard, planner_config(options), snapshot);
}

}  // namespace

core::VehicleState VehicleAgent::decide(const core::Yard& yard, const core::Snapshot& snapshot,
                                        const PolicyOptions& options, const core::TickPlan* shared_plan,
                                        const core::IsolatedView* shared_view) {
  // Nobody heard this vehicle's last state in time, so everyone plans around where it may
  // be; it keeps to that by holding still (the stale-peer rule, docs/design.md, section 5).
  if (state_ && core::is_stale(snapshot, id_)) return hold(yard, snapshot);
  core::VehicleState next;
  if (plans_jointly(options.policy)) {
    std::optional<core::TickPlan> own;
    if (shared_plan == nullptr) own = joint_plan(yard, options, snapshot);
    const core::TickPlan& plan = shared_plan != nullptr ? *shared_plan : *own;
    auto it = std::lower_bound(plan.next.begin(), plan.next.end(), id_,
                               [](const core::VehicleState& v, core::VehicleId id) { return v.vehicle < id; });
    if (it == plan.next.end() || it->vehicle != id_) {
      throw std::logic_error("[yard::agent::VehicleAgent::decide] vehicle [" + std::to_string(id_) +
                             "] is not in the plan of tick " + std::to_string(snapshot.tick));
    }
    next = *it;
  } else {
    std::optional<core::IsolatedView> own;
    if (shared_view == nullptr) own.emplace(yard, snapshot, options.model);
    next = (shared_view != nullptr ? *shared_view : *own).decide(id_);
  }
  state_ = next;
  return next;
}

VehicleHost::VehicleHost(const core::Yard& yard, transport::Bus& bus, VehicleHostConfig config)
    : yard_(yard), bus_(bus), config_(config), inbox_(bus, yard) {
  if (config_.first > config_.last) {
    throw std::invalid_argument("[yard::agent::VehicleHost] empty vehicle range " + std::to_string(config_.first) +
                                "-" + std::to_string(config_.last));
  }
  core::ParticipantStatus status;
  status.role = core::ParticipantRole::vehicles;
  status.name = "vehicles " + std::to_string(config_.first) + "-" + std::to_string(config_.last);
  status.first_vehicle = config_.first;
  status.last_vehicle = config_.last;
  presence_.emplace(bus_, std::move(status));
}

std::optional<core::VehicleState> VehicleHost::state_of(core::VehicleId vehicle) const {
  auto it = agents_.find(vehicle);
  if (it == agents_.end()) return last_exited_ && last_exited_->vehicle == vehicle ? last_exited_ : std::nullopt;
  return it->second.state();
}

void VehicleHost::take_over(const core::Snapshot& snapshot, bool everything) {
  for (const auto& v : snapshot.vehicles) {
    if (!serves(v.vehicle) || v.status == core::VehicleStatus::exited || served_.count(v.vehicle) != 0U) continue;
    // After the first tick, only vehicles this host has never served: an arrival it missed
    // while joining, which yardsim has stopped since. Not one of its own that has left, whose
    // last state yardsim may simply not have heard of in time.
    if (!everything && !core::is_stale(snapshot, v.vehicle)) continue;
    // yardsim's word on a vehicle it declared stopped is newer than the last agreed state.
    auto state = inbox_.stopped_state(v.vehicle);
    if (!state || state->tick < v.tick) state = v;
    if (state->status == core::VehicleStatus::exited) continue;
    agents_.try_emplace(v.vehicle, v.vehicle, *state);
    served_.insert(v.vehicle);
    ++recovered_;
  }
}

core::VehicleState VehicleAgent::hold(const core::Yard& yard, const core::Snapshot& snapshot) {
  if (!state_)
    throw std::logic_error("[yard::agent::VehicleAgent::hold] vehicle " + std::to_string(id_) + " has no state");
  // Events still apply: a task that ends now has ended.
  core::VehicleState held = core::apply_events(yard, snapshot, *state_);
  held.path.clear();
  held.plan_blocked = true;
  state_ = held;
  return held;
}

void VehicleHost::report_waiting(core::Tick waiting_for) {
  if (presence_->report_waiting(inbox_, waiting_for) && on_rejoin_) on_rejoin_(presence_->rejoin_note());
}

bool VehicleHost::step(core::Tick k) {
  if (start_ && k < *start_) return true;  // before this host joined
  inbox_.poll();
  if (!start_) {
    const auto first = inbox_.first_tick();
    if (!first) {
      report_waiting(k);
      return false;
    }
    // Tick 0 opens only once every host has joined. Seeing a later tick first means the run
    // is under way (this host restarted): its events may have gone out before this host
    // matched, so the first whole tick is the next one.
    start_ = *first == 0 ? 0 : *first + 1;
    // With an open roster yardsim opens the tick of an arrival only once its vehicle's host has
    // decided the tick before: the ticks a newcomer skipped count as decided.
    if (*start_ > 0 && inbox_.run().open_roster) presence_->decided(*first, inbox_.run().run_id);
    if (k < *start_) return true;
  }
  if (!inbox_.ready_for(k, yard_.stations().size())) {
    // Joining under way, a tick it cannot decide yet (a stale vehicle it has never seen) is
    // one the run may have left behind: the next one will do, and what this one showed is
    // kept (as agreed) for it.
    if (k == *start_ && k > 0 && inbox_.tick(k + 1)) {
      inbox_.forget_before(k);
      start_ = k + 1;
      return true;
    }
    // Nobody waits for an open-roster host without a vehicle in the yard, and a newcomer's
    // first Ticks may have gone out before it matched: it skips what the run has left behind.
    // Its own vehicle's arrival is not among those ticks, since yardsim opens that one only
    // once this host has decided the tick before.
    if (inbox_.run().open_roster && agents_.empty() && inbox_.newest_tick().value_or(k) > k) {
      inbox_.forget_before(k);
      return true;
    }
    report_waiting(k);
    return false;
  }
  if (inbox_.tick(k)->final_tick) {
    finished_ = true;
    presence_->decided(k, inbox_.run().run_id);
    return true;
  }
  const core::Snapshot snapshot = inbox_.snapshot(yard_, k);
  // Taking over mid-run, this host's view may differ from everyone else's in the vehicles it
  // recovers; it moves nothing for that one tick, which is always safe (a new arrival stays
  // outside, a recovered vehicle is stale and held anyway). A newcomer to an open roster
  // (lockstep, so nobody is stale) recovers nothing and sees what everyone sees.
  const bool first_tick = k == *start_ && k > 0;
  const std::size_t recovered_before = recovered_;
  if (*start_ > 0) take_over(snapshot, first_tick);
  const bool taking_over = first_tick && (!inbox_.run().open_roster || recovered_ > recovered_before);
  for (const auto& a : snapshot.arrivals) {
    if (!serves(a.vehicle)) continue;
    if (taking_over)
      agents_.try_emplace(a.vehicle, a.vehicle, core::arrived_vehicle(a));  // waits outside this tick
    else
      agents_.try_emplace(a.vehicle, a.vehicle);
    served_.insert(a.vehicle);
  }
  std::optional<core::TickPlan> plan;
  std::optional<core::IsolatedView> view;
  if (config_.share_plans && !agents_.empty()) {
    if (plans_jointly(config_.policy.policy)) {
      plan = joint_plan(yard_, config_.policy, snapshot);
      if (plan->replanned) ++replans_;
    } else {
      view.emplace(yard_, snapshot, config_.policy.model);
    }
    ++plan_evaluations_;
  }
  std::vector<core::VehicleState> decided;
  decided.reserve(agents_.size());
  for (auto& [id, agent] : agents_) {
    decided.push_back(
        taking_over ? agent.hold(yard_, snapshot)
                    : agent.decide(yard_, snapshot, config_.policy, plan ? &*plan : nullptr, view ? &*view : nullptr));
    decided.back().run_id = inbox_.run().run_id;
    if (!config_.share_plans) ++plan_evaluations_;
    bus_.publish(decided.back());
  }
  sent_.record(std::move(decided));
  for (const auto& [id, agent] : agents_) {
    if (!agent.exited()) continue;
    last_exited_ = agent.state();
    leaving_.emplace_back(k, id);
    last_exit_tick_ = k;
  }
  std::erase_if(agents_, [](const auto& entry) { return entry.second.exited(); });
  // Soon after it left, nobody needs a vehicle's last states any more: every peer decided the
  // tick after from them, and a resend covers only the last two ticks. Not much later
  // either: a retired instance's samples stop leaving holes in the writer's history, which
  // Fast DDS announces as GAPs of every missing sequence number at each heartbeat.
  while (!leaving_.empty() && leaving_.front().first <= k - kRetireAfterTicks) {
    bus_.retire_vehicle(leaving_.front().second);
    leaving_.pop_front();
  }
  inbox_.forget_before(k);
  presence_->decided(k, inbox_.run().run_id);  // the states leave with it, one batch sample (Bus::flush)
  if (inbox_.run().open_roster && every_vehicle_left(k)) finished_ = true;
  return true;
}

bool VehicleHost::every_vehicle_left(core::Tick k) const {
  if (!agents_.empty()) return false;
  const core::VehicleId capacity = inbox_.run().vehicle_capacity;
  const std::uint64_t ids = config_.first >= capacity ? 0 : std::min(config_.last, capacity - 1) - config_.first + 1;
  // Everyone decided the tick after the last exit from its state once Tick exit+2 opened.
  return served_.size() >= ids && k >= last_exit_tick_ + 2;
}

void VehicleHost::resend() {
  ++resends_;
  sent_.resend(bus_);
  presence_->resend();
}

}  // namespace yard::agent
