#include "yard/agent/vehicle_host.hpp"

#include <algorithm>
#include <stdexcept>

namespace yard::agent {
namespace {

bool plans_jointly(core::PolicyKind policy) {
  return policy != core::PolicyKind::isolated;
}

core::OrchestratedConfig planner_config(const PolicyOptions& options) {
  core::OrchestratedConfig config = options.orchestrated;
  config.meter_entrance = options.policy == core::PolicyKind::orchestrated_metered;
  return config;
}

}  // namespace

core::VehicleState VehicleAgent::decide(const core::Yard& yard, const core::Snapshot& snapshot,
                                        const PolicyOptions& options, const core::TickPlan* shared_plan,
                                        const core::IsolatedView* shared_view) {
  if (state_ && core::is_stale(snapshot, id_)) {
    // Nobody heard this vehicle's last state in time, so everyone plans around where it may
    // be; it keeps to that by holding still (the stale-peer rule, DESIGN §5). Events still
    // apply: a task that ends now has ended.
    core::VehicleState held = core::apply_events(yard, snapshot, *state_);
    held.path.clear();
    held.plan_blocked = true;
    state_ = held;
    return held;
  }
  core::VehicleState next;
  if (plans_jointly(options.policy)) {
    std::optional<core::TickPlan> own;
    if (shared_plan == nullptr) own = core::plan_tick(yard, planner_config(options), snapshot);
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
    if (shared_view == nullptr) own.emplace(yard, snapshot);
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

bool VehicleHost::step(core::Tick k) {
  inbox_.poll();
  if (!inbox_.ready_for(k, yard_.stations().size())) {
    presence_->report_discovery();
    return false;
  }
  if (inbox_.tick(k)->final_tick) {
    finished_ = true;
    presence_->decided(k, inbox_.run().run_id);
    return true;
  }
  const core::Snapshot snapshot = inbox_.snapshot(yard_, k);
  for (const auto& a : snapshot.arrivals) {
    if (serves(a.vehicle)) agents_.try_emplace(a.vehicle, a.vehicle);
  }
  std::optional<core::TickPlan> plan;
  std::optional<core::IsolatedView> view;
  if (config_.share_plans && !agents_.empty()) {
    if (plans_jointly(config_.policy.policy)) {
      plan = core::plan_tick(yard_, planner_config(config_.policy), snapshot);
      if (plan->replanned) ++replans_;
    } else {
      view.emplace(yard_, snapshot);
    }
    ++plan_evaluations_;
  }
  std::vector<core::VehicleState> decided;
  decided.reserve(agents_.size());
  for (auto& [id, agent] : agents_) {
    decided.push_back(agent.decide(yard_, snapshot, config_.policy, plan ? &*plan : nullptr, view ? &*view : nullptr));
    decided.back().run_id = inbox_.run().run_id;
    if (!config_.share_plans) ++plan_evaluations_;
    bus_.publish(decided.back());
  }
  sent_.record(std::move(decided));
  for (const auto& [id, agent] : agents_) {
    if (agent.exited()) last_exited_ = agent.state();
  }
  std::erase_if(agents_, [](const auto& entry) { return entry.second.exited(); });
  inbox_.forget_before(k);
  presence_->decided(k, inbox_.run().run_id);
  return true;
}

void VehicleHost::resend() {
  ++resends_;
  sent_.resend(bus_);
  presence_->resend();
}

}  // namespace yard::agent
