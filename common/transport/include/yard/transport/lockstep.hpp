#pragma once
/// Receive side of the lockstep tick protocol (docs/design.md, section 5): buffers what a Bus delivers by
/// tick, so that a participant deciding tick k reads exactly the states of k-1 and the
/// events of k, whatever order they arrived in. Not thread-safe; one per participant.

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "yard/core/snapshot.hpp"
#include "yard/transport/bus.hpp"
#include "yard/transport/validation.hpp"

namespace yard::transport {

/// Every sample passes a MessageValidator first: what fails is dropped, counted and
/// reported (rate-limited) through `on_rejection`, and never reaches a snapshot.
class LockstepInbox {
 public:
  /// `bus` and `yard` must outlive the inbox.
  LockstepInbox(Bus& bus, const core::Yard& yard);

  /// Joins the run of a RunConfig received before the inbox existed (process::join_run).
  /// Without it, the inbox joins the first RunConfig it receives.
  void join(const Received<core::RunConfig>& run);
  [[nodiscard]] bool joined() const { return validator_.joined(); }
  /// This inbox reads the run from outside the lockstep (MessageValidator::read_from_outside).
  void read_from_outside() { validator_.read_from_outside(); }
  /// The run joined; run_id 0 before that.
  [[nodiscard]] const core::RunConfig& run() const { return validator_.run(); }
  /// Called with a line for the 1st to 10th rejection of each reason, then for every 1000th.
  std::function<void(const std::string&)> on_rejection;
  [[nodiscard]] const RejectionCounts& rejections() const { return validator_.counts(); }
  /// Claims passed from a silent host to a restarted one (MessageValidator::check).
  [[nodiscard]] std::uint64_t handovers() const { return validator_.handovers(); }
  /// Where yardsim last said `vehicle` stands since it declared it stopped (paced runs: its
  /// agent went silent), for a restarted host to recover from.
  [[nodiscard]] std::optional<core::VehicleState> stopped_state(core::VehicleId vehicle) const;
  /// The status yardsim last published for `station` since it declared it stopped (paced
  /// runs: its host went silent): the one everyone last agreed on, for a restarted station
  /// host to carry on from.
  [[nodiscard]] std::optional<core::StationStatus> stopped_status(core::StationId station) const;
  /// What of the roster no claim covers yet (MessageValidator::unclaimed); empty once every
  /// vehicle id, and if `stations` a stations host, is claimed.
  [[nodiscard]] std::string unclaimed(bool stations) const { return validator_.unclaimed(stations); }
  /// The most readers matched that any participant's newest ParticipantStatus reports (its
  /// own included); 0 before any (see DiscoveryWatch).
  [[nodiscard]] std::size_t most_matched_readers() const;
  /// True when some participant reports (ParticipantStatus) having decided a tick after k
  /// while Tick k+1 has not come here: the world sent it, and this participant's stream of
  /// the world's samples has stalled (see DiscoveryWatch). Only a paced run lets peers get
  /// ahead of a host, and only a host that has not decided a tick yet asks.
  [[nodiscard]] bool left_behind(core::Tick k) const { return newest_peer_tick_ > k && !tick(k + 1); }
  /// True when some participant reports (ParticipantStatus) having decided tick k: everything
  /// deciding k needs was sent and reached it. For a host that has decided ticks before and is
  /// still not ready for k, some writer's stream to this participant has stalled (StallWatch).
  [[nodiscard]] bool outrun(core::Tick k) const { return newest_peer_tick_ >= k; }
  /// The first Tick received, for a host joining a run that is already under way.
  [[nodiscard]] std::optional<core::Tick> first_tick() const { return first_tick_; }

  /// Takes everything the bus holds.
  void poll();
  [[nodiscard]] std::optional<core::TickMessage> tick(core::Tick k) const;
  /// The newest Tick held (older ones may be missing, or dropped by forget_before).
  [[nodiscard]] std::optional<core::Tick> newest_tick() const;
  /// True when Tick k and all the events it announces are here.
  [[nodiscard]] bool has_events_of(core::Tick k) const;
  /// True while only the world's samples can bring tick k closer: Tick k or an event it
  /// announces is missing (Bus::wait_for_world).
  [[nodiscard]] bool awaits_world(core::Tick k) const { return !has_events_of(k); }
  /// States of tick t received so far (sorted by vehicle id, one per vehicle, newest kept).
  [[nodiscard]] std::vector<core::VehicleState> vehicle_states(core::Tick t) const;
  [[nodiscard]] std::vector<core::StationStatus> station_statuses(core::Tick t) const;
  [[nodiscard]] std::size_t vehicle_state_count(core::Tick t) const;
  [[nodiscard]] std::size_t station_status_count(core::Tick t) const;
  /// The vehicles as everyone deciding tick k sees them, sorted by id: the states of k-1,
  /// except that a vehicle Tick k lists as stale appears with its last agreed state (the
  /// newest state of it that was not itself stale, or its arrival) and any state of k-1 it
  /// sent is ignored, so that every participant decides from the same facts.
  [[nodiscard]] std::vector<core::VehicleState> vehicles_for(core::Tick k) const;
  /// The stations as everyone deciding tick k sees them, sorted by id: the statuses of k-1,
  /// except that a station Tick k lists as stale appears with its last agreed status (or, for
  /// a host that joined under way, yardsim's word on it), so that it admits nobody new.
  [[nodiscard]] std::vector<core::StationStatus> stations_for(core::Tick k) const;
  /// True when everything deciding tick k needs is here: Tick k with all its events, for
  /// tick 0 a claim on every vehicle id (and a stations host if `stations` > 0), the
  /// `vehicles_expected` vehicle states of k-1 (but those of the vehicles it lists as
  /// stale) and, if `stations` > 0, that many statuses (an agreed one for each stale station).
  [[nodiscard]] bool ready_for(core::Tick k, std::size_t stations) const;
  /// What ready_for(k, stations) still lacks, in words; empty when ready.
  [[nodiscard]] std::string missing_for(core::Tick k, std::size_t stations) const;
  /// The canonical snapshot for deciding tick k: states of k-1 and events of k.
  [[nodiscard]] core::Snapshot snapshot(const core::Yard& yard, core::Tick k) const;
  /// Tick k is decided: remembers the agreed state of every vehicle (see vehicles_for) and
  /// drops everything older than tick k-1.
  void forget_before(core::Tick k);

 private:
  void handle(const Received<core::VehicleState>& r);
  void handle(const Received<core::StationStatus>& r);
  void rejected(Verdict verdict);
  /// Adds the samples the bus dropped as undecodable since the last call to the rejections.
  void count_undecodable();
  /// What stands for a vehicle a Tick lists as stale: its last agreed state, else yardsim's
  /// word on it (a host that joined under way); null when this host has neither yet.
  [[nodiscard]] const core::VehicleState* stand_in_for(core::VehicleId vehicle) const;
  /// The same for a stale station: the newer of its agreed status and yardsim's word.
  [[nodiscard]] const core::StationStatus* stand_in_for_station(core::StationId station) const;
  template <typename T>
  void hold(std::vector<Received<T>>& held, const Received<T>& r);

  Bus& bus_;
  MessageValidator validator_;
  RejectionCounts reported_;
  std::uint64_t undecodable_counted_ = 0;
  // States and statuses whose sender has not claimed their key yet, in arrival order.
  std::vector<Received<core::VehicleState>> held_states_;
  std::vector<Received<core::StationStatus>> held_statuses_;
  std::map<core::Tick, core::TickMessage> ticks_;
  // Keyed by vehicle: a sample sent again after a stall (see DriveOptions::resend) replaces
  // its first copy instead of counting twice.
  std::map<core::Tick, std::map<core::VehicleId, core::Arrival>> arrivals_;
  std::map<core::Tick, std::map<core::VehicleId, core::TaskCompletion>> completions_;
  std::map<core::Tick, std::map<core::VehicleId, core::InspectionFailure>> failures_;
  std::map<core::Tick, std::map<core::VehicleId, core::VehicleState>> vehicles_;
  std::map<core::Tick, std::map<core::StationId, core::StationStatus>> stations_;
  // Per vehicle, the newest state every participant decided from (see vehicles_for).
  std::map<core::VehicleId, core::VehicleState> agreed_;
  std::map<core::VehicleId, core::VehicleState> stopped_;  // sent by yardsim
  std::map<core::StationId, core::StationStatus> agreed_stations_;
  std::map<core::StationId, core::StationStatus> stopped_stations_;  // sent by yardsim
  std::optional<core::Tick> first_tick_;
  std::map<SenderId, std::size_t> matched_readers_by_sender_;
  core::Tick newest_peer_tick_ = -1;  // the newest tick any ParticipantStatus says was decided
  [[nodiscard]] std::size_t fresh_state_count(core::Tick k) const;
  [[nodiscard]] std::size_t station_count_for(core::Tick k) const;
};

/// Watches a participant's discovery while it waits for the run to start, and rejoins its
/// bus (Bus::rejoin, which keeps its GUID) each time discovery has left it short for `after`
/// (left behind: Bus::renew_readers instead):
/// - alone: no reader but its own matched to its writers, and no writer matched on some
///   topic it reads;
/// - behind: another participant reports (ParticipantStatus) more readers matched than this
///   one has, so a participant that is there has not matched this one;
/// - unheard (check_heard, for a participant that only reads, such as a monitor, during the
///   run): what it hears of the run falls short of what the run announces, e.g. ticks whose
///   vehicle states never all arrive because some host has not matched it;
/// - left behind (a host joining a paced run under way): its peers decide ticks whose Tick
///   never reaches it (LockstepInbox::left_behind).
/// Fast DDS 2.9's secure discovery can leave a participant either way for good
/// (docs/vendor-issues.md); a participant still starting up is never short for as long.
class DiscoveryWatch {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kAfter{10'000};

  explicit DiscoveryWatch(std::chrono::milliseconds after = kAfter) : after_(after) {}
  /// Call while waiting, with the most readers any other participant reports matched (0
  /// for none heard, and for a participant with no writers); true when it rejoined `bus`
  /// just now. `now` for tests.
  bool check(Bus& bus, std::size_t reported, Clock::time_point now = Clock::now()) {
    return check(bus, reported, false, now);
  }
  /// The same, with whether this host is left behind (LockstepInbox::left_behind).
  bool check(Bus& bus, std::size_t reported, bool left_behind, Clock::time_point now = Clock::now());
  /// Call while reading a run, with whether what this participant heard falls short of what
  /// the run announced; true when it rejoined `bus` just now.
  bool check_heard(Bus& bus, bool short_of_run, Clock::time_point now = Clock::now());
  /// How many times it rejoined.
  [[nodiscard]] int rejoins() const { return rejoins_; }
  /// One line for the log on the last rejoin.
  [[nodiscard]] std::string note() const;

 private:
  enum class Shortfall : std::uint8_t { alone, behind, unheard, left_behind };
  bool rejoin_if_short_for_long(Bus& bus, std::optional<Shortfall> shortfall, Clock::time_point now);

  std::chrono::milliseconds after_;
  std::optional<Clock::time_point> short_since_;
  Shortfall last_ = Shortfall::alone;  ///< how it was short when it last rejoined
  int rejoins_ = 0;
};

/// Watches a participant during the run for a tick that stalls while its peers have got past
/// it: another participant reports (ParticipantStatus) having decided what this one still
/// waits for, so every sample it lacks was sent and reached someone. Resending repairs a
/// sample lost on the way; it cannot repair a reader whose stream from some writer has
/// stopped for good, which Fast DDS 2.9 can leave after a secured participant rejoined
/// (docs/vendor-issues.md). After `after` on one tick, it renews the bus's readers
/// (Bus::renew_readers): state topics come again from transient-local history, the events
/// from the resends everyone stalled makes. Every `after` again while the same tick stays
/// stuck; a tick that moves on starts the wait over. A watch made with `renewals_before_rejoin`
/// leaves the domain and joins it again instead (Bus::rejoin) once that many renewals in a row
/// have not moved the tick, where the backend can: a participant whose own view of a peer has
/// gone bad (kept keys of a peer that joined again) new readers cannot mend. A stall on the
/// tick a rejoin was for, or on the next, rejoins again at once: the new participant's own
/// authentication with some peer has fallen short, which Fast DDS 2.9 can leave too
/// (docs/vendor-issues.md). Not thread-safe.
class StallWatch {
 public:
  using Clock = std::chrono::steady_clock;
  /// A lockstep tick takes milliseconds and a lost sample is resent every 500 ms; well under
  /// the 30 s a run gives one tick.
  static constexpr std::chrono::milliseconds kAfter{5'000};

  explicit StallWatch(std::chrono::milliseconds after = kAfter,
                      std::optional<int> renewals_before_rejoin = std::nullopt)
      : after_(after), renewals_before_rejoin_(renewals_before_rejoin) {}
  /// Call while tick `waiting_for` waits, with whether peers have got past what it needs
  /// (`outrun`); true when it renewed the readers of `bus`, or rejoined, just now. `now` for
  /// tests.
  bool check(Bus& bus, core::Tick waiting_for, bool outrun, Clock::time_point now = Clock::now());
  /// How many times it renewed the readers.
  [[nodiscard]] int renewals() const { return renewals_; }
  /// How many times it rejoined the domain.
  [[nodiscard]] int rejoins() const { return rejoins_; }
  /// Whether the last time check() returned true it rejoined (else it renewed the readers):
  /// a participant that rejoined has written nothing yet.
  [[nodiscard]] bool rejoined_last() const { return rejoined_last_; }
  /// One line for the log on the last renewal or rejoin.
  [[nodiscard]] std::string note() const;

 private:
  std::chrono::milliseconds after_;
  std::optional<int> renewals_before_rejoin_;
  core::Tick tick_ = -1;  ///< the tick the wait is for
  std::optional<Clock::time_point> stuck_since_;
  int renewals_in_a_row_ = 0;    ///< renewals since the tick last moved or the bus rejoined
  core::Tick rejoined_at_ = -1;  ///< the tick the last rejoin was for, -1 before any
  int renewals_ = 0;
  int rejoins_ = 0;
  bool rejoined_last_ = false;
};

/// What a station or vehicle-agent host tells the world on ParticipantStatus: that it joined
/// (tick -1) and how far its discovery has got, again when that changes before its first
/// tick (at most every kReportEvery), and every tick it decides. Not thread-safe; one per
/// host, sharing the host's Bus.
class Presence {
 public:
  using Clock = std::chrono::steady_clock;
  /// Matched counts change once per endpoint matched, thousands of times while a yard of a
  /// hundred participants discovers itself, and every report reaches every participant: one
  /// report per change would cost the square of the participants in samples each time round.
  static constexpr std::chrono::milliseconds kReportEvery{250};

  /// Publishes `status` (its tick set to -1) at once.
  Presence(Bus& bus, core::ParticipantStatus status);
  /// Before the first decided tick: publishes again if the matched counts changed (the last
  /// change at most kReportEvery late), and
  /// rejoins the bus when discovery left it short (DiscoveryWatch; `reported` is what the
  /// inbox heard, LockstepInbox::most_matched_readers). True when it rejoined just now. Cheap
  /// enough to call on every poll. `left_behind`: LockstepInbox::left_behind of the tick it
  /// waits for.
  bool report_discovery(std::size_t reported, bool left_behind, Clock::time_point now = Clock::now());
  /// While tick `waiting_for` is not ready in `inbox`: before the first decided tick, the
  /// discovery report above; after it, renews the bus's readers when peers got past the tick
  /// long ago (StallWatch). True when it rejoined or renewed just now.
  bool report_waiting(const LockstepInbox& inbox, core::Tick waiting_for);
  /// One line for the log on the last rejoin or renewal.
  [[nodiscard]] const std::string& rejoin_note() const { return note_; }
  /// Tick k is decided (for the run `run_id`).
  void decided(core::Tick k, std::uint64_t run_id);
  /// Publishes the current status again (after a stall).
  void resend() { bus_.publish(status_); }
  [[nodiscard]] const core::ParticipantStatus& status() const { return status_; }

 private:
  bool refresh_matches();
  void publish_status(Clock::time_point now);
  Bus& bus_;
  core::ParticipantStatus status_;
  Clock::time_point reported_at_;
  bool unreported_change_ = false;
  DiscoveryWatch watch_;
  StallWatch stall_watch_;
  std::string note_;
};

/// What a host published for its last two decided ticks, to send again after a stall: a
/// peer still deciding tick k needs the samples of k-1, the world those of k. Older first, so
/// that keep-last-2 history ends up holding both.
template <typename Sample>
class RecentSamples {
 public:
  void record(std::vector<Sample> latest) {
    previous_ = std::move(latest_);
    latest_ = std::move(latest);
  }
  void resend(Bus& bus) const {
    for (const auto& s : previous_) bus.publish(s);
    for (const auto& s : latest_) bus.publish(s);
    bus.flush();
  }

 private:
  std::vector<Sample> previous_;
  std::vector<Sample> latest_;
};

/// How drive_ticks waits and what it says while it does.
struct DriveOptions {
  std::chrono::milliseconds idle{std::chrono::seconds(60)};       ///< give up when a tick takes this long
  std::chrono::milliseconds warn_after{std::chrono::seconds(5)};  ///< then say once what is missing
  /// What tick k still lacks ("Tick 5 itself; ..."), for the warning and the error.
  std::function<std::string(core::Tick)> explain;
  std::function<void(const std::string&)> warn;
  /// While a tick stalls, call `resend` this often. Everyone who stalls sends its part of the
  /// current and the previous tick again, so a sample a transport lost for good (it happens
  /// between DDS vendors, and under fault injection) is replaced; copies are idempotent.
  std::chrono::milliseconds resend_after{500};
  std::function<void()> resend;
  /// True while tick k waits for the world alone (LockstepInbox::awaits_world): the wait
  /// between tries is then Bus::wait_for_world.
  std::function<bool(core::Tick)> awaits_world;
};

/// Calls step(k) for k = 0, 1, ... (each until it returns true) until finished(); waits on
/// `bus` between tries. Warns once per tick after `warn_after`; throws std::runtime_error
/// when tick k has not come for `idle`, naming what it lacks.
template <typename Step, typename Finished>
void drive_ticks(Bus& bus, Step step, Finished finished, const DriveOptions& options) {
  using Clock = std::chrono::steady_clock;
  core::Tick k = 0;
  auto waiting_since = Clock::now();
  auto resent_at = waiting_since;
  bool warned = false;
  auto lacking = [&] { return options.explain ? "; still missing: " + options.explain(k) : std::string(); };
  while (!finished()) {
    if (step(k)) {
      ++k;
      waiting_since = resent_at = Clock::now();
      warned = false;
      continue;
    }
    const auto now = Clock::now();
    const auto waited = now - waiting_since;
    if (options.resend && now - resent_at > options.resend_after) {
      resent_at = now;
      options.resend();
    }
    if (waited > options.idle) {
      throw std::runtime_error("tick " + std::to_string(k) + " did not come (or not all of its samples) within " +
                               std::to_string(options.idle.count() / 1000) + " s" + lacking() +
                               " (is yardsim still running?)");
    }
    if (!warned && waited > options.warn_after && options.warn) {
      warned = true;
      options.warn("tick " + std::to_string(k) + " waiting for " +
                   std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(waited).count() / 1000) + " s" +
                   lacking());
    }
    constexpr std::chrono::milliseconds kRetry{5};
    if (options.awaits_world && options.awaits_world(k)) {
      bus.wait_for_world(kRetry);
    } else {
      bus.wait(kRetry);
    }
  }
}

/// Blocks until the run's RunConfig (transient-local) arrives on `bus`; throws
/// std::runtime_error after `timeout`, naming the domain's silence. The sender is yardsim's,
/// for LockstepInbox::join. A participant alone meanwhile rejoins (DiscoveryWatch), telling
/// `on_rejoin` if given.
Received<core::RunConfig> await_run_config(Bus& bus, std::chrono::milliseconds timeout,
                                           const std::function<void(const std::string&)>& on_rejoin = {});

/// What differs between the published run and this process's own settings, empty if they
/// match. `policy` and `seed` are checked only when given.
std::string run_mismatch(const core::RunConfig& run, const core::Yard& yard, std::optional<core::PolicyKind> policy,
                         std::optional<std::uint64_t> seed);

}  // namespace yard::transport
