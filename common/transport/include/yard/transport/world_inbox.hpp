#pragma once
/// Receive side of the world (yardsim), beside LockstepInbox for the hosts: every vehicle
/// state, host status and station status the world reads passes one MessageValidator here,
/// and the hosts that announced themselves are kept as a roster. What the accepted samples
/// mean (ground truth, who is late) is the world's business. Not thread-safe; one per world.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "yard/transport/bus.hpp"
#include "yard/transport/validation.hpp"

namespace yard::transport {

class WorldInbox {
 public:
  /// `bus` and `yard` must outlive the inbox. The world trusts no sender for what it
  /// publishes itself; it never reads those topics. `expected_hosts` closes the roster: once
  /// that many hosts are known, a participant with a new name is an impostor (unless
  /// `run.open_roster`: then newcomers may claim the vehicle ids nobody holds).
  WorldInbox(Bus& bus, const core::Yard& yard, const core::RunConfig& run, std::uint32_t expected_hosts);

  /// Takes everything the bus holds. Vehicle states are checked for content and sender, not
  /// for their step (an impossible step of a host's own vehicle is ground truth) and the
  /// accepted ones appended to `states`; a state whose sender claimed no vehicles is counted
  /// as wrong_sender (the world holds nothing back). Host statuses update the roster. Station
  /// statuses are checked and appended to `statuses` only when it is not null; the world's
  /// own topics are dropped.
  void poll(std::vector<core::VehicleState>& states, std::vector<core::StationStatus>* statuses);
  /// Takes the host statuses only.
  void poll_hosts();

  /// Tick k is open: samples of later ticks are from the future.
  void saw_tick(core::Tick k) { validator_.saw_tick(k); }
  /// Counts a sample the world refuses for a reason of its own (a vehicle not arrived yet).
  void reject(Rejection reason, const std::string& what) { validator_.count(reason, what); }
  [[nodiscard]] const RejectionCounts& rejections() const { return validator_.counts(); }

  /// The newest status of each host that announced itself, by name.
  [[nodiscard]] const std::map<std::string, core::ParticipantStatus>& hosts() const { return hosts_; }
  /// How many hosts have decided tick t.
  [[nodiscard]] std::size_t hosts_done(core::Tick t) const;

 private:
  Bus& bus_;
  MessageValidator validator_;
  std::uint32_t expected_hosts_;
  std::map<std::string, core::ParticipantStatus> hosts_;
};

}  // namespace yard::transport
