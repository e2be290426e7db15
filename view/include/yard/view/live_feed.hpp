#pragma once
/// Follows a live run from outside it: a participant that only reads (role monitor), never in
/// the lockstep (it publishes nothing, so nobody waits for it). It records into a Timeline
/// each tick the world has closed, from the vehicle states every participant sees, checked by
/// the same MessageValidator the hosts use. Not thread-safe itself; the Timeline it fills is.

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "yard/transport/bus.hpp"
#include "yard/transport/lockstep.hpp"
#include "yard/view/timeline.hpp"

namespace yard::view {

class LiveFeed {
 public:
  /// `bus` must outlive the feed. `run` is the RunConfig the bus received (await_run_config),
  /// `yard` the yard it names.
  LiveFeed(transport::Bus& bus, const transport::Received<core::RunConfig>& run, core::Yard yard);

  [[nodiscard]] Timeline& timeline() { return *timeline_; }
  /// Takes what the bus holds and records every tick now complete; true once the run is over.
  /// Call it every kPollInterval or so: each call takes every topic, so that calling it
  /// for each sample costs the view (and the machine the run shares) more than the samples.
  bool poll();
  static constexpr std::chrono::milliseconds kPollInterval{50};
  /// Samples dropped by validation, for the log.
  std::function<void(const std::string&)> on_rejection;
  /// Where a rejoin of the bus is reported: when the ticks it records keep lacking vehicle
  /// states or station statuses (some participant has not matched the view), or no Tick has
  /// come while participants report ticks decided (the world has not matched it), it joins
  /// the domain again (transport::DiscoveryWatch::check_heard).
  std::function<void(const std::string&)> on_rejoin;

  /// A tick counts as complete once the next Tick is here with the states it expects, or this
  /// long after the next Tick reached the view (a straggler's state is then no longer waited for).
  static constexpr std::chrono::seconds kGiveUpAfter{5};
  /// Ticks recorded without every state the next Tick announced.
  [[nodiscard]] std::uint64_t incomplete_ticks() const { return incomplete_ticks_; }
  /// The tick recorded last lacked vehicle states or station statuses the next Tick announced;
  /// or no Tick has come while some participant reports a tick decided; or ticks come while
  /// some vehicle id, or the stations, has no host's claim here (a run starts only once all
  /// are claimed, so a host has not matched the view): kept up for DiscoveryWatch::after, the
  /// view joins the domain again.
  [[nodiscard]] bool hears_less_than_run() const {
    if (next_ < 0) return inbox_.outrun(0);
    return last_recorded_incomplete_ || !inbox_.unclaimed(true).empty();
  }

 private:
  /// The states Tick k+1 announces for tick k are all here.
  [[nodiscard]] bool has_every_state(core::Tick k) const;
  /// Every station that Tick k+1 does not list as stale has its status of tick k here.
  [[nodiscard]] bool has_every_status(core::Tick k) const;
  /// Tick k may be recorded: it has every state, or waited kGiveUpAfter for the rest.
  [[nodiscard]] bool complete(core::Tick k) const;
  void record(core::Tick k, bool keep_paths);
  void finish(core::Tick end);

  transport::Bus& bus_;
  transport::DiscoveryWatch watch_;
  bool last_recorded_incomplete_ = false;
  core::RunConfig run_;
  std::unique_ptr<Timeline> timeline_;
  transport::LockstepInbox inbox_;  // checks against timeline_'s yard, so comes after it
  core::Tick next_ = -1;            // the oldest tick not recorded yet; -1 before the first Tick
  core::Tick newest_tick_ = -1;
  std::optional<core::Tick> final_tick_;
  std::map<core::Tick, std::chrono::steady_clock::time_point> opened_;  // when each Tick reached the view
  std::uint64_t incomplete_ticks_ = 0;
  std::vector<std::optional<VehicleChange>> last_;  // by vehicle: its newest recorded change
  core::Tick last_road_move_ = 0;
  std::optional<std::pair<core::Tick, std::string>> stranded_;  // the first stranded vehicle seen
  bool over_ = false;
};

}  // namespace yard::view
