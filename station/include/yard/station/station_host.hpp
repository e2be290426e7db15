#pragma once
/// Station agents: each owns its own capacity, admits the vehicles asking at its gate and
/// broadcasts its utilization. One host serves one station or all of a yard's, over one Bus.
/// Not thread-safe; drive it from one thread.

#include <optional>
#include <string>
#include <vector>

#include "yard/core/station_rules.hpp"
#include "yard/transport/lockstep.hpp"

namespace yard::station {

class StationHost {
 public:
  /// `stations` are the ids this host serves; `bus` must outlive the host. Announces itself
  /// on ParticipantStatus at once, and after every tick it decides.
  StationHost(const core::Yard& yard, transport::Bus& bus, std::vector<core::StationId> stations);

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
  /// Decides and publishes tick k if its Tick and events are here. Returns false if not yet.
  /// A host that first sees a tick after 0 joined a run under way (it was restarted): it
  /// returns true for every tick before the next one and, for a station yardsim has declared
  /// stopped, carries on from the status yardsim kept (paced runs).
  bool step(core::Tick k);
  /// The first tick this host decides: 0, or later for a host that joined under way.
  [[nodiscard]] std::optional<core::Tick> first_tick() const { return start_; }
  [[nodiscard]] bool finished() const { return finished_; }
  /// Publishes the statuses of the last two decided ticks and the host's status again, for a
  /// participant that lost one (see transport::DriveOptions::resend).
  void resend();
  /// What deciding tick k still lacks, in words (for a stalled tick's log line).
  [[nodiscard]] std::string waiting_for(core::Tick k) const;
  /// True while deciding tick k waits for the world's samples alone (DriveOptions::awaits_world).
  [[nodiscard]] bool awaits_world(core::Tick k) const { return inbox_.awaits_world(k); }

 private:
  /// While tick `waiting_for` is not ready: the discovery report before the first decided
  /// tick, the stall watch after it (transport::Presence::report_waiting).
  void report_waiting(core::Tick waiting_for);
  std::function<void(const std::string&)> on_rejoin_;
  const core::Yard& yard_;
  transport::Bus& bus_;
  transport::LockstepInbox inbox_;
  std::vector<core::StationId> stations_;
  std::vector<core::StationStatus> last_;
  // Per station, the status everyone last decided from (see LockstepInbox::stations_for):
  // the previous status for the next one while this host's own went unheard in time.
  std::vector<std::optional<core::StationStatus>> agreed_;
  std::optional<core::Tick> start_;
  std::string lacking_;  // why the last step returned false, beyond what the inbox lacks
  bool finished_ = false;
  std::optional<transport::Presence> presence_;
  transport::RecentSamples<core::StationStatus> sent_;
};

}  // namespace yard::station
