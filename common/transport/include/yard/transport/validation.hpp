#pragma once
/// Checks every received sample before it may reach planning (docs/design.md, section 5 "Faults"): it must
/// belong to this run, come from the participant that serves its key, name a vehicle and a
/// station that exist, keep its cells on the grid and on the road, move no farther than one
/// step from the vehicle's accepted state of the tick before, carry a contiguous path, keep
/// every number in range, and not come from a tick nobody can have reached yet. What fails
/// is dropped and counted by reason. Not thread-safe; one per receiving participant.

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "yard/core/messages.hpp"
#include "yard/transport/bus.hpp"

namespace yard::transport {

enum class Rejection : std::uint8_t {
  wrong_run,          ///< run id is not that of the RunConfig this participant joined
  wrong_sender,       ///< not from yardsim, or not from the host that claimed the vehicle or station
  conflicting_claim,  ///< ParticipantStatus claiming vehicles or a name another participant holds
  unknown_vehicle,    ///< vehicle id outside the run's vehicle capacity
  unknown_station,    ///< station id that the yard does not have
  cell_off_grid,      ///< a cell outside the map (other than the off-road marker)
  cell_not_road,      ///< a vehicle on the road in a cell that is not drivable
  impossible_move,    ///< not one legal step from the vehicle's accepted state of the tick before
  bad_path,           ///< planned path with a cell off the map or the road, or a jump
  out_of_range,       ///< an enumeration, count, bay, trust, charge or tick outside its range
  from_the_future,    ///< a tick beyond the newest Tick seen plus one
  undecodable,        ///< bytes that do not decode as the topic's type, dropped by the backend
};
inline constexpr std::size_t kRejectionKinds = 12;
const char* to_string(Rejection reason);

struct RejectionCounts {
  std::array<std::uint64_t, kRejectionKinds> by_reason{};
  [[nodiscard]] std::uint64_t total() const;
  RejectionCounts& operator+=(const RejectionCounts& other) {
    for (std::size_t i = 0; i < kRejectionKinds; ++i) by_reason[i] += other.by_reason[i];
    return *this;
  }
  [[nodiscard]] std::uint64_t operator[](Rejection r) const { return by_reason[static_cast<std::size_t>(r)]; }
  /// "wrong_run 3, bad_path 2", or "none".
  [[nodiscard]] std::string describe() const;
};

/// What a check says about one sample.
enum class Verdict : std::uint8_t {
  accept,
  reject,
  /// Fine so far, but its sender has not claimed its key yet (ParticipantStatus may arrive
  /// after the first states of a host): hold it and ask again after the next claims.
  hold,
};

class MessageValidator {
 public:
  /// `yard` must outlive the validator.
  explicit MessageValidator(const core::Yard& yard) : yard_(yard) {}

  /// Before join(), every lockstep sample is held; RunConfig is checked by join itself.
  void join(const core::RunConfig& run, SenderId world);
  [[nodiscard]] bool joined() const { return joined_; }
  [[nodiscard]] const core::RunConfig& run() const { return run_; }
  /// The sender of the RunConfig joined: yardsim.
  [[nodiscard]] SenderId world() const { return world_; }

  /// The newest Tick accepted. In lockstep, samples of later ticks than this plus one cannot
  /// exist yet. Before the first Tick any tick goes: a host joining a run under way cannot
  /// know how far it has got. Paced (RunConfig::paced), the clock opens ticks without waiting for anyone,
  /// so a receiver that fell behind, or whose copy of a Tick is being repaired, may see its
  /// peers' samples of up to kPacedLead ticks it has not seen opened; so may a host that joins
  /// an open roster (RunConfig::open_roster) under way.
  void saw_tick(core::Tick k) { newest_tick_ = std::max(newest_tick_, k); }
  static constexpr core::Tick kPacedLead = 1024;
  /// For a reader outside the lockstep (yard-view): nobody waits for it, so it may fall behind
  /// the run and see samples of ticks it has not read opened yet, paced or not, as a paced
  /// receiver may (kPacedLead).
  void read_from_outside() { outside_ = true; }

  Verdict check(const Received<core::RunConfig>& r);
  Verdict check(const Received<core::TickMessage>& r);
  Verdict check(const Received<core::Arrival>& r);
  Verdict check(const Received<core::TaskCompletion>& r);
  Verdict check(const Received<core::InspectionFailure>& r);
  /// `previous`: this vehicle's accepted state of the tick before, when the receiver has it.
  /// `first`: true when the receiver knows this is the vehicle's first state (its arrival).
  Verdict check(const Received<core::VehicleState>& r, const core::VehicleState* previous, bool first = false);
  Verdict check(const Received<core::StationStatus>& r);
  /// Records the claim of an accepted status: a vehicles host claims its id range, any host
  /// its name; the first claimant keeps it. In a paced run a claimant that has not been
  /// heard from for kSilentTicks ticks is taken for gone: a new participant claiming the
  /// same name and range (the host restarted) takes its claim over (handovers()).
  Verdict check(const Received<core::ParticipantStatus>& r);
  /// VehicleState from yardsim is accepted for any vehicle: in a paced run it speaks for the
  /// vehicles it has declared stopped (their agents gone), so that a restarted host can
  /// recover where they are.
  static constexpr core::Tick kSilentTicks = 32;
  /// Claims passed to a new participant so far, and the last one in words.
  [[nodiscard]] std::uint64_t handovers() const { return handovers_; }
  [[nodiscard]] const std::string& last_handover() const { return last_handover_; }

  /// What of the run's roster no accepted claim covers yet: vehicle ids of [0,
  /// run().vehicle_capacity) that no host claimed, and, if `stations`, a stations host, in
  /// words ("vehicles 10-18, a stations host"); empty once every id and role is claimed.
  /// With an open roster (RunConfig::open_roster) vehicle ids are claimed during the run and
  /// only the stations host counts.
  /// Claims go to whoever makes them first, so a host decides nothing before it has heard
  /// every real host: a participant that joins a live run then finds every claim taken.
  [[nodiscard]] std::string unclaimed(bool stations) const;

  /// From now on a participant with a name not seen before is refused (conflicting_claim):
  /// yardsim knows every host once it starts tick 0, so a newcomer is an impostor.
  void close_roster() { roster_closed_ = true; }

  /// Counts a rejection decided outside check() (a held sample that never got a claimant).
  void count(Rejection reason, const std::string& what, std::uint64_t samples = 1) {
    counts_.by_reason[static_cast<std::size_t>(reason)] += samples;
    last_ = what + ": " + to_string(reason);
  }
  [[nodiscard]] const RejectionCounts& counts() const { return counts_; }
  /// The last rejection, in words ("VehicleState of vehicle 7 at tick 12: bad_path"), for a
  /// rate-limited log line.
  [[nodiscard]] const std::string& last_rejection() const { return last_; }

 private:
  Verdict reject(Rejection reason, const std::string& what);
  [[nodiscard]] bool known_station(core::StationId id) const;
  [[nodiscard]] bool plain_cell(core::Cell c) const { return c == core::kOffRoad || yard_.contains(c); }
  std::optional<Rejection> content(const core::VehicleState& s, const core::VehicleState* previous, bool first) const;
  std::optional<Rejection> content(const core::StationStatus& s) const;

  const core::Yard& yard_;
  bool joined_ = false;
  core::RunConfig run_;
  SenderId world_ = 0;
  core::Tick newest_tick_ = -1;
  bool outside_ = false;
  // With an open roster a newcomer's first Ticks may have gone out before it matched, while
  // the states of those ticks still reach it from the writers' history.
  [[nodiscard]] core::Tick future_lead() const { return run_.paced || outside_ || run_.open_roster ? kPacedLead : 1; }
  struct Claim {
    core::VehicleId first;
    core::VehicleId last;
    SenderId sender;
  };
  std::map<core::VehicleId, Claim> vehicle_claims_;  // by first id
  std::map<std::string, SenderId> names_;
  std::map<SenderId, bool> station_hosts_;
  // The stations host whose status of a station was accepted first serves it from then on.
  std::map<core::StationId, SenderId> station_senders_;
  bool roster_closed_ = false;
  std::map<SenderId, core::Tick> last_heard_;  // newest tick each host said it decided
  // Paced: participants whose claim was refused because its holder may still be alive. Their
  // samples wait (Verdict::hold) instead of being dropped, for the handover every receiver
  // makes a tick or so apart.
  std::map<SenderId, bool> pending_;
  std::uint64_t handovers_ = 0;
  std::string last_handover_;
  [[nodiscard]] bool gone(SenderId sender) const;
  void hand_over(SenderId from, SenderId to, const std::string& name);
  RejectionCounts counts_;
  std::string last_;
};

}  // namespace yard::transport
