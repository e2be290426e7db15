#pragma once
/// The world: arrivals (Poisson), task completions (Table I), inspection failures, the
/// clock, and ground truth (collisions, capacity, facility failure, gridlock), metrics and
/// the trace. Just another participant on the Bus. Not thread-safe.

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/sim/summary.hpp"
#include "yard/sim/trace.hpp"
#include "yard/transport/bus.hpp"
#include "yard/transport/lockstep.hpp"
#include "yard/transport/world_inbox.hpp"

namespace yard::sim {

class StationWatch;
class WorldMetrics;

/// The choices of the task time distributions the paper leaves open, for sensitivity runs.
/// Only the world draws task times, so agents and stations need not know them.
struct TaskTimeChoices {
  /// Charge needs are Table I's normal (60 +- 30 min) truncated to [0, this], minutes.
  double charge_max_minutes = 120.0;
  /// Mean parking dwell (Table I: 2 min, standard deviation 2 min), minutes.
  double parking_dwell_minutes = 2.0;
  friend bool operator==(const TaskTimeChoices&, const TaskTimeChoices&) = default;
};

/// Throws std::invalid_argument naming the value: a charge maximum under 1 minute or a
/// negative parking dwell.
void check_task_times(const TaskTimeChoices& choices);

struct WorldConfig {
  std::uint32_t demand = 60;  ///< expected arrivals in the window (rate demand / 5 h)
  core::PolicyKind policy = core::PolicyKind::orchestrated;
  core::Model model = core::Model::yardmesh;  ///< stated in RunConfig; every participant follows it
  std::uint64_t seed = 1;
  bool drain = true;  ///< after the window, run until every vehicle has left
  core::Tick window_ticks = core::kWindowTicks;
  core::Tick gridlock_ticks = core::ticks_from_seconds(30 * 60);  ///< no road vehicle moved this long
  /// A drain in which no vehicle has left the yard for this long (counted from the end of
  /// the window or the last exit) ends as a gridlock.
  core::Tick drain_limit_ticks = 4 * core::kWindowTicks;
  double inspection_failure_rate = 0.005;
  TaskTimeChoices task_times;
  /// Station and vehicle-agent hosts that must acknowledge every tick (ParticipantStatus).
  /// With an open roster, the hosts there from the start; the others join during the run.
  std::uint32_t participants = 2;
  /// Vehicle hosts join during the run, each before its vehicles arrive, and leave after
  /// (RunConfig::open_roster): a tick with an arrival opens only once the vehicle's host has
  /// decided the tick before (unserved_arrivals). Lockstep only.
  bool open_roster = false;
  /// Ticks open on the clock (yardsim run --pace), not when everyone has decided: a tick may
  /// begin before the one before it is complete, and the vehicles whose states are missing
  /// then are listed as stale in the Tick (the stale-peer rule, docs/design.md, section 5). Ground truth is
  /// still checked tick by tick, in order, once every state of a tick is in; hosts need not
  /// acknowledge ticks.
  bool paced = false;
  /// Paced runs: a station whose status has missed this many ticks in a row is declared
  /// stopped (its host is gone; see StationWatch). 0: never.
  core::Tick station_stop_ticks = 0;
  /// core::parameters_hash of the policy parameters every planner of the run uses, stated in
  /// RunConfig so that a process with other parameters refuses to join.
  std::uint64_t policy_hash = 0;
};

/// Table I service times, minutes (mean, standard deviation), by station kind; parking's
/// mean is the dwell of `choices`.
struct ServiceTime {
  double mean_minutes;
  double sd_minutes;
};
ServiceTime service_time(core::StationKind kind, const TaskTimeChoices& choices = {});

/// Arrival ticks of a run: a Poisson process of rate demand / window over the window.
std::vector<core::Arrival> arrival_schedule(const WorldConfig& config);

class World {
 public:
  /// `bus` and `trace` (may be null) must outlive the world.
  World(const core::Yard& yard, transport::Bus& bus, WorldConfig config, TraceWriter* trace);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  [[nodiscard]] core::RunConfig run_config() const;
  /// Publishes RunConfig and writes the trace header.
  void start();
  /// Publishes the events of tick k, then Tick k. Vehicles whose state of k-1 is not here yet
  /// (paced runs only; in lockstep tick k-1 is complete by now) are listed in it as stale,
  /// and so are stations whose status of k-1 is not; a station stale for
  /// `WorldConfig::station_stop_ticks` ticks is declared stopped and its last agreed status
  /// published, for a restarted station host to recover from.
  void begin_tick(core::Tick k);
  /// Reads the states that have arrived and checks ground truth, records metrics and the
  /// trace for every tick up to k whose states are all here, in order. Once tick k is done,
  /// returns whether the run is over (then call finish(k)); before that, returns nullopt.
  std::optional<bool> try_end_tick(core::Tick k);
  /// The oldest tick whose ground truth is still waiting for states.
  [[nodiscard]] core::Tick oldest_open_tick() const { return processed_ + 1; }
  /// Paced runs: every vehicle whose state of tick t is still missing is declared stopped
  /// (its agent is gone or hopelessly late). From then on its ground truth is to hold still
  /// where it was, until a state of it comes again (its host restarted, or caught up); it
  /// stays stale for everyone meanwhile, a stopped obstacle. Its held state is published,
  /// so that a restarted host can recover it. Returns the vehicles stopped, in words.
  std::string stop_silent(core::Tick t);
  /// try_end_tick for a bus that delivers at once (inproc): a missing state is an error.
  bool end_tick(core::Tick k);
  /// Vehicles whose state of tick k has not arrived yet, for error messages.
  [[nodiscard]] std::string missing_states(core::Tick k) const;
  /// Hosts that announced themselves, with the last tick each decided ("vehicles 0-31 at
  /// tick 17") and, where discovery is incomplete, what each has matched.
  [[nodiscard]] std::string participants() const;
  /// Hosts that have not decided tick k yet.
  [[nodiscard]] std::string hosts_behind(core::Tick k) const;
  /// Open roster: the vehicles arriving in tick k that no host serves yet, in words ("7, 8");
  /// a host serves one once it has decided tick k-1 (for tick 0: joined and matched every
  /// participant). Empty when tick k may open, and always without an open roster.
  std::string unserved_arrivals(core::Tick k);
  [[nodiscard]] bool open_roster() const { return config_.open_roster; }
  /// Hosts that announced themselves so far, gone ones included.
  [[nodiscard]] std::size_t hosts_known() const;
  /// True once `WorldConfig::participants` hosts have announced themselves and every one of
  /// them, the world included, has matched every participant's readers and writers on every
  /// topic: before that a sample of tick 0 could be dropped by a reader that does not yet
  /// know its writer.
  bool all_joined();
  /// The most readers matched that a joined host reports (DiscoveryWatch); 0 before any.
  [[nodiscard]] std::size_t most_matched_readers() const;
  /// Publishes the final Tick k+1 and writes the end of the trace.
  void finish(core::Tick k);
  /// Publishes RunConfig, the events and the Tick last sent (by begin_tick or finish) again,
  /// for a participant that lost one; copies are idempotent.
  void resend();
  /// Paced runs: a host whose last decided tick is the same as at the previous call, while
  /// the world has sent the tick after it, gets that tick's events again (up to
  /// kMaxBehindResends times). Paced, the world moves on without it, so an event that host
  /// never got (sent, say, before its reader of that topic matched, as a restarted host's
  /// readers match one topic at a time) would hold it up for good. Call at the resend
  /// interval; copies are idempotent. Returns how many ticks it sent again.
  std::size_t resend_to_hosts_behind();
  /// Lockstep runs with hosts in other processes, while the oldest open tick stalls: renews
  /// the world's readers once it has waited transport::StallWatch::kAfter while some host
  /// already decided it, which no host does before the world's samples of it went out; after
  /// two renewals in vain the world joins the domain again where the backend can (at once
  /// when the stall is on the tick of its last rejoin or the next), and publishes RunConfig
  /// anew. Call at the resend interval, which sends the open ticks' events
  /// again; true when it renewed or rejoined just now (renewal_note says which).
  bool renew_readers_if_outrun();
  [[nodiscard]] std::string renewal_note() const { return stall_watch_.note(); }
  /// Waits up to `timeout` for every reader to acknowledge the world's samples (Bus::settle),
  /// so that a reader nobody waits for, such as yard-view, gets the final Tick before the
  /// world leaves; false if some reader had not by then.
  bool settle(std::chrono::milliseconds timeout) { return bus_.settle(timeout); }
  /// True once every host has acknowledged the last Tick sent (after finish: the end).
  bool all_finished();
  [[nodiscard]] const RunSummary& summary() const { return summary_; }
  /// Ids 0..vehicle_capacity()-1 may arrive in this run.
  [[nodiscard]] std::uint32_t vehicle_capacity() const { return static_cast<std::uint32_t>(schedule_.size()); }

 private:
  struct Vehicle {
    bool arrived = false;
    bool active = false;
    bool has_last = false;
    core::VehicleState last;
    core::Tick task_end = -1;
    core::Tick exit_tick = -1;
    bool stopped = false;  // see stop_silent
    core::Tick stopped_at = -1;
    // Events sent after the tick of `last`: whoever decides its next state applies them (its
    // agent, or the world itself while the vehicle is stopped).
    std::vector<core::TaskCompletion> completions_due;
    std::vector<core::InspectionFailure> failures_due;
    core::StationId task_station = core::kNoStation;
    std::uint32_t parking_visits = 0;
  };
  void check_vehicle(core::Tick k, const core::VehicleState& state, Vehicle& record);
  [[nodiscard]] bool expected_at(core::VehicleId id, core::Tick t) const;
  /// Open roster: a vehicle host every one of whose vehicles has left; it has gone too.
  [[nodiscard]] bool host_gone(const core::ParticipantStatus& host) const;
  /// Open roster: every host there at tick 0 that has not gone has decided tick t.
  [[nodiscard]] bool founding_hosts_done(core::Tick t) const;
  [[nodiscard]] bool complete(core::Tick t) const;
  bool end_one_tick(core::Tick k);
  [[nodiscard]] core::VehicleState held_state(core::VehicleId id, core::Tick t) const;
  void start_task(core::Tick k, const core::VehicleState& state, Vehicle& record);
  /// Paced runs: true while a vehicle or station is stopped because its host went silent.
  [[nodiscard]] bool outage() const;
  void fail(core::Tick k, RunResult result, std::string cause);

  const core::Yard& yard_;
  transport::Bus& bus_;
  WorldConfig config_;
  TraceWriter* trace_;
  std::vector<core::Arrival> schedule_;
  std::size_t next_arrival_ = 0;
  std::vector<std::string> founding_hosts_;  ///< the hosts known when tick 0 opened
  std::vector<Vehicle> vehicles_;
  RunSummary summary_;
  bool over_ = false;
  core::Tick last_road_move_ = 0;
  std::unique_ptr<WorldMetrics> metrics_;
  std::map<core::Tick, std::map<core::VehicleId, core::VehicleState>> received_;
  struct SentEvents {
    core::TickMessage tick;
    std::vector<core::Arrival> arrivals;
    std::vector<core::TaskCompletion> completions;
    std::vector<core::InspectionFailure> failures;
  };
  SentEvents sent_;
  /// Its arrivals, completions and failures; not its Tick.
  void publish_events_again(const SentEvents& events);
  /// Paced runs: what begin_tick sent in the last kRecentTicks ticks, oldest first, and, by
  /// host name, the tick it had decided at the last resend_to_hosts_behind and how many
  /// times the world has sent it the next one since.
  static constexpr std::size_t kRecentTicks = 4096;
  static constexpr int kMaxBehindResends = 20;
  std::deque<SentEvents> recent_;
  struct LastLook {
    core::Tick decided;
    int resends;
  };
  std::map<std::string, LastLook> last_looks_;
  /// Two renewals that did not move the tick, then the world joins the domain again: its own
  /// state of one host may be what broke (docs/vendor-issues.md, "A host the world no longer
  /// hears after a secured rejoin").
  transport::StallWatch stall_watch_{transport::StallWatch::kAfter, 2};
  std::uint64_t run_id_ = 0;
  core::Tick processed_ = -1;  // ground truth is done up to here
  struct TaskEnd {
    core::Tick tick;
    core::VehicleId vehicle;
    core::StationId station;
  };
  std::deque<TaskEnd> task_ends_;  // announced, not traced yet
  core::Tick over_tick_ = -1;
  transport::WorldInbox inbox_;
  std::unique_ptr<StationWatch> stations_;  // paced runs only
  // Reads the vehicle states, host statuses and station statuses that have arrived.
  void take_samples();
};

}  // namespace yard::sim
