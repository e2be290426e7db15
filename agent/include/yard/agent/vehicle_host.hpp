#pragma once
/// Vehicle agents. A VehicleAgent is one vehicle: it broadcasts its state and path, runs the
/// same deterministic decision as every other vehicle and moves itself. A VehicleHost runs
/// the agents of a range of vehicle ids over one Bus (one DDS participant per process).
/// Not thread-safe; drive a host from one thread.

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include "yard/core/isolated.hpp"
#include "yard/core/orchestrated.hpp"
#include "yard/transport/lockstep.hpp"

namespace yard::agent {

struct PolicyOptions {
  core::PolicyKind policy = core::PolicyKind::orchestrated;
  core::OrchestratedConfig orchestrated;
  core::Model model = core::Model::yardmesh;     ///< the run's (RunConfig::model)
  core::Tick window_ticks = core::kWindowTicks;  ///< the run's arrival window (RunConfig::window_ticks)
};

class VehicleAgent {
 public:
  explicit VehicleAgent(core::VehicleId id) : id_(id) {}
  /// An agent that takes over a vehicle already in the yard (its host restarted mid-run).
  VehicleAgent(core::VehicleId id, core::VehicleState recovered) : id_(id), state_(std::move(recovered)) {}
  [[nodiscard]] core::VehicleId id() const { return id_; }

  /// Decides this vehicle's state at snapshot.tick. `shared_plan` / `shared_view`, when
  /// given, must have been computed from this very snapshot (agents of one process share
  /// them); otherwise the agent computes the whole decision itself. A vehicle the snapshot
  /// lists as stale holds still where it really is (its own last state), events applied.
  core::VehicleState decide(const core::Yard& yard, const core::Snapshot& snapshot, const PolicyOptions& options,
                            const core::TickPlan* shared_plan, const core::IsolatedView* shared_view);
  /// Holds still for snapshot.tick where the vehicle really is, events applied (the move of a
  /// stale vehicle, and of every vehicle of a host on the tick it takes over). Needs state().
  core::VehicleState hold(const core::Yard& yard, const core::Snapshot& snapshot);
  [[nodiscard]] const std::optional<core::VehicleState>& state() const { return state_; }
  [[nodiscard]] bool exited() const { return state_ && state_->status == core::VehicleStatus::exited; }

 private:
  core::VehicleId id_;
  std::optional<core::VehicleState> state_;
};

struct VehicleHostConfig {
  core::VehicleId first = 0;                                               ///< lowest id served
  core::VehicleId last = std::numeric_limits<core::VehicleId>::max() - 1;  ///< highest id served
  PolicyOptions policy;
  /// Agents of this host share one evaluation of the plan per snapshot (memoized by the
  /// snapshot's hash). Off: every agent computes it itself; the result must be identical.
  bool share_plans = true;
};

class VehicleHost {
 public:
  VehicleHost(const core::Yard& yard, transport::Bus& bus, VehicleHostConfig config);
  /// Joins the run of a RunConfig taken before the host existed (process::join_run); without
  /// it the host joins the first RunConfig it receives.
  void join(const transport::Received<core::RunConfig>& run) { inbox_.join(run); }
  /// Where each dropped sample is reported (rate-limited); see transport::LockstepInbox.
  void on_rejection(std::function<void(const std::string&)> report) { inbox_.on_rejection = std::move(report); }
  /// Where a rejoin of the host's participant during the start (transport::DiscoveryWatch),
  /// or a renewal of its readers during the run (transport::StallWatch), is reported.
  void on_rejoin(std::function<void(const std::string&)> report) { on_rejoin_ = std::move(report); }
  /// Received samples dropped by validation, by reason.
  [[nodiscard]] const transport::RejectionCounts& rejections() const { return inbox_.rejections(); }
  /// Decides and publishes tick k for every active agent if Tick k and its events are here.
  /// A host that joins a paced run under way (restarted) returns true at once for the ticks
  /// before the first whole one it can see, then takes over its vehicles already in the yard
  /// from the last state the others or yardsim hold of them (recovered()). With an open roster
  /// (RunConfig::open_roster) a host joins before its vehicles arrive and finishes once every
  /// id it serves has arrived and left, two ticks after the last left (everyone has its last
  /// state then), so that its process ends with its vehicle.
  bool step(core::Tick k);
  /// Vehicles taken over when joining a run under way.
  [[nodiscard]] std::size_t recovered() const { return recovered_; }
  /// The first tick this host decides: 0, or later when it joined a run under way.
  [[nodiscard]] std::optional<core::Tick> first_tick() const { return start_; }
  [[nodiscard]] bool finished() const { return finished_; }
  /// Publishes this host's states of its last two decided ticks and its status again, for a
  /// peer or the world that lost one (see transport::DriveOptions::resend).
  void resend();
  /// What deciding tick k still lacks, in words (for a stalled tick's log line).
  [[nodiscard]] std::string waiting_for(core::Tick k) const { return inbox_.missing_for(k, yard_.stations().size()); }
  /// True while deciding tick k waits for the world's samples alone (DriveOptions::awaits_world).
  [[nodiscard]] bool awaits_world(core::Tick k) const { return inbox_.awaits_world(k); }
  [[nodiscard]] std::size_t active_agents() const { return agents_.size(); }
  /// Plan evaluations so far (one per tick when shared, one per agent and tick otherwise).
  [[nodiscard]] std::uint64_t plan_evaluations() const { return plan_evaluations_; }
  [[nodiscard]] std::uint64_t replans() const { return replans_; }
  /// Times resend() was called: ticks that stalled for a lost sample, roughly.
  [[nodiscard]] std::uint64_t resends() const { return resends_; }
  /// The last state decided for `vehicle`, if this host serves it and it is in the yard.
  [[nodiscard]] std::optional<core::VehicleState> state_of(core::VehicleId vehicle) const;

 private:
  /// While tick `waiting_for` is not ready: the discovery report before the first decided
  /// tick, the stall watch after it (transport::Presence::report_waiting).
  void report_waiting(core::Tick waiting_for);
  std::function<void(const std::string&)> on_rejoin_;
  [[nodiscard]] bool serves(core::VehicleId id) const { return id >= config_.first && id <= config_.last; }

  const core::Yard& yard_;
  transport::Bus& bus_;
  VehicleHostConfig config_;
  transport::LockstepInbox inbox_;
  std::map<core::VehicleId, VehicleAgent> agents_;
  bool finished_ = false;
  std::uint64_t plan_evaluations_ = 0;
  std::uint64_t replans_ = 0;
  std::uint64_t resends_ = 0;
  std::optional<transport::Presence> presence_;
  transport::RecentSamples<core::VehicleState> sent_;
  std::optional<core::VehicleState> last_exited_;
  std::optional<core::Tick> start_;
  std::size_t recovered_ = 0;
  std::set<core::VehicleId> served_;  // every vehicle this host has had an agent for
  core::Tick last_exit_tick_ = -1;    // the tick the last of its vehicles left in
  /// Open roster: every id this host serves has arrived and left, and tick k is the second
  /// after the last exit.
  [[nodiscard]] bool every_vehicle_left(core::Tick k) const;
  // Vehicles that left, by the tick they left in, until their instance is retired
  // (transport::Bus::retire_vehicle) kRetireAfterTicks later.
  std::deque<std::pair<core::Tick, core::VehicleId>> leaving_;
  static constexpr core::Tick kRetireAfterTicks = 16;
  void take_over(const core::Snapshot& snapshot, bool everything);
};

}  // namespace yard::agent
