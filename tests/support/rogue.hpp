#pragma once
/// A hostile participant for tests: publishes, over its own Bus, what a buggy or malicious
/// participant could put on the wire during a live run (docs/design.md, section 5 "Faults"): teleports,
/// another vehicle's id, garbage paths, wrong-run and future samples, unknown ids, and
/// claims on vehicles and names that others hold. Every kind targets one validation reason.
/// Not thread-safe.

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/transport/bus.hpp"
#include "yard/transport/topics.hpp"

namespace yard::testing {

class Rogue {
 public:
  /// `yard` and `bus` must outlive the rogue.
  Rogue(const core::Yard& yard, transport::Bus& bus, std::uint64_t seed);

  /// Takes what the bus holds: the run, the newest Tick, the latest state of each vehicle.
  void listen();
  /// One round of every attack against the newest tick seen; false until a RunConfig and a
  /// Tick and a vehicle state have been seen.
  bool attack();
  /// Forgeries that need nothing seen (a participant that cannot read the run): a RunConfig,
  /// ticks, events and states of the topics `role` writes, claiming tick `k`.
  void attack_blind(core::Tick k, transport::Role role);
  /// Participants other than this one whose samples arrived, any topic.
  [[nodiscard]] std::size_t senders_heard() const { return senders_.size(); }
  /// How many samples of each topic arrived from others.
  [[nodiscard]] const std::map<std::string, std::uint64_t>& heard() const { return heard_; }
  [[nodiscard]] core::Tick newest_tick() const { return newest_; }
  [[nodiscard]] bool run_over() const { return over_; }
  /// The vehicle states or station statuses of the tick before the newest Tick, as that Tick
  /// announces them, are not all here (for a listener: some participant has not matched this
  /// one, or they are still on the way); or no Tick has come while a participant of the run
  /// reports a tick decided; or ticks come while a host's claim was never heard.
  [[nodiscard]] bool hears_less_than_run() const;
  /// Samples sent so far by kind ("teleport", "impersonation", ...).
  [[nodiscard]] const std::map<std::string, std::uint64_t>& sent() const { return sent_; }

 private:
  template <typename Sample>
  void send(const char* kind, const Sample& sample) {
    bus_.publish(sample);
    ++sent_[kind];
  }
  [[nodiscard]] core::Cell far_road_cell(core::Cell from);
  [[nodiscard]] core::Cell blocked_cell() const;

  const core::Yard& yard_;
  transport::Bus& bus_;
  std::mt19937_64 random_;
  bool joined_ = false;
  bool over_ = false;
  core::RunConfig run_;
  transport::SenderId world_ = 0;
  core::Tick newest_ = -1;
  core::Tick newest_decided_ = -1;                     ///< the newest tick a participant of the run reports decided
  std::map<core::VehicleId, core::VehicleId> claims_;  ///< vehicle id ranges hosts claimed, first to last
  bool stations_claimed_ = false;
  /// Some vehicle id of the run, or the stations, has no host's claim heard here.
  [[nodiscard]] bool claims_short() const;
  std::map<core::VehicleId, core::VehicleState> latest_;
  std::map<core::Tick, std::size_t> expected_states_;               ///< by tick k: states of k-1 Tick k announces
  std::map<core::Tick, std::set<core::VehicleId>> states_heard_;    ///< by tick: vehicles whose state arrived
  std::map<core::Tick, std::size_t> expected_statuses_;             ///< by tick k: statuses of k-1 (stations not stale)
  std::map<core::Tick, std::set<core::StationId>> statuses_heard_;  ///< by tick: stations whose status arrived
  std::map<std::string, std::uint64_t> sent_;
  std::set<transport::SenderId> senders_;
  std::map<std::string, std::uint64_t> heard_;
  transport::SenderId self_ = 0;  ///< learnt from the first forgery that comes back
};

}  // namespace yard::testing
