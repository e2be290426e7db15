#include "yard/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "run_peers.hpp"
#include "yard/transport/builtin.hpp"
#include "yard/transport/inproc_bus.hpp"

namespace yard::sim {
namespace {

using Clock = std::chrono::steady_clock;

/// Fills the tick-time percentiles of `summary` from per-tick wall times (microseconds).
void tick_percentiles(std::vector<double> micros, RunSummary& summary) {
  if (micros.empty()) return;
  std::sort(micros.begin(), micros.end());
  summary.tick_p50_ms = micros[micros.size() / 2] / 1000.0;
  summary.tick_p99_ms = micros[static_cast<std::size_t>(0.99 * static_cast<double>(micros.size() - 1))] / 1000.0;
}

/// When tick k is due when pacing at `pace` (> 0) x real time.
Clock::time_point due(double pace, Clock::time_point start, core::Tick k) {
  return start + std::chrono::microseconds(static_cast<std::int64_t>(
                     static_cast<double>(k) * static_cast<double>(core::kTickMilliseconds) * 1000.0 / pace));
}

/// Sleeps until tick k is due when pacing at `pace` x real time.
void pace_tick(double pace, Clock::time_point start, core::Tick k) {
  if (pace <= 0.0) return;
  std::this_thread::sleep_until(due(pace, start, k));
}

/// The world's configuration for this run: paced runs count a station's silence in ticks of
/// the clock, since a silent station holds up no tick and the wall clock of an open tick
/// cannot measure it as it does for vehicles.
WorldConfig world_config(const RunOptions& options) {
  WorldConfig config = options.world;
  config.policy_hash = core::parameters_hash(options.orchestrated);
  if (options.external_participants == 0) {
    if (config.open_roster)
      throw std::invalid_argument("an open roster needs the hosts in other processes (--external)");
    return config;
  }
  config.participants = static_cast<std::uint32_t>(options.external_participants);
  config.paced = options.pace > 0.0;
  if (config.open_roster && config.paced) {
    throw std::invalid_argument("an open roster runs in lockstep: vehicle hosts joining a paced run find it moved on");
  }
  if (config.paced) {
    const double tick_ms = static_cast<double>(core::kTickMilliseconds) / options.pace;
    const double stop_ms = std::chrono::duration<double, std::milli>(options.stop_after).count();
    config.station_stop_ticks = std::max<core::Tick>(1, static_cast<core::Tick>(std::ceil(stop_ms / tick_ms)));
  }
  return config;
}

/// The lockstep run loop: opens each tick, lets the peers of this process decide it, closes
/// it when every state is in, sends again after a stall, fails a tick that takes too long,
/// and, paced, opens the next tick on the clock whoever is late.
class RunLoop {
 public:
  RunLoop(World& world, RunPeers& peers, const RunOptions& options, bool paced)
      : world_(world), peers_(peers), options_(options), paced_(paced) {}

  RunSummary run() {
    const auto joining = Clock::now();
    peers_.start(world_);
    started_ = Clock::now();
    core::Tick k = 0;
    for (;; ++k) {
      pace_tick(options_.pace, started_, k);
      report_progress(k, false);
      await_arrival_hosts(k);
      const std::optional<bool> over = run_tick(k);
      if (over && *over) break;
    }
    world_.finish(k);
    see_the_end(k);
    RunSummary summary = world_.summary();
    summary.stalled_ticks = stalled_ticks_;
    peers_.add_to(summary);
    if (world_.open_roster()) {
      summary.open_roster = true;
      summary.hosts_joined = static_cast<std::uint32_t>(world_.hosts_known());
      summary.roster_wait_s = std::chrono::duration<double>(roster_wait_).count();
    }
    if (peers_.measures_ticks()) {
      summary.join_s = std::chrono::duration<double>(started_ - joining).count();
      tick_percentiles(std::move(tick_micros_), summary);
    }
    return summary;
  }

 private:
  /// Tick k, from its opening until it closes (true: the run is over) or, paced, until the
  /// clock opens the next one (nullopt).
  std::optional<bool> run_tick(core::Tick k) {
    const auto tick_start = Clock::now();
    world_.begin_tick(k);
    opened_.emplace(k, tick_start);
    // Paced, a tick need not stall for a host to be stuck: the clock moves on without it.
    if (paced_ && tick_start - looked_behind_at_ >= peers_.resend_after()) {
      looked_behind_at_ = tick_start;
      (void)world_.resend_to_hosts_behind();
    }
    auto resent_at = tick_start;
    bool stalled = false;
    while (true) {
      if (peers_.step(k)) {
        if (const auto over = world_.try_end_tick(k)) {
          report_incidents();
          tick_micros_.push_back(std::chrono::duration<double, std::micro>(Clock::now() - tick_start).count());
          return over;
        }
      }
      report_incidents();
      // Paced, the clock opens the next tick whether or not this one is complete; whoever is
      // late is stale in it (the stale-peer rule, docs/design.md, section 5).
      if (paced_ && Clock::now() >= due(options_.pace, started_, k + 1)) return std::nullopt;
      opened_.erase(opened_.begin(), opened_.lower_bound(world_.oldest_open_tick()));
      const core::Tick open_tick = opened_.empty() ? k : opened_.begin()->first;
      if (paced_ && !opened_.empty() && Clock::now() - opened_.begin()->second > options_.stop_after) {
        // Its host is gone or hopelessly late: a stopped obstacle, not a reason to give up.
        (void)world_.stop_silent(open_tick);
        continue;
      }
      if (Clock::now() - resent_at >= peers_.resend_after()) {
        if (!stalled) ++stalled_ticks_;
        stalled = true;
        resent_at = Clock::now();
        world_.resend();
        peers_.resend();
        if (world_.renew_readers_if_outrun() && options_.on_incident)
          options_.on_incident("the world: " + world_.renewal_note());
      }
      const auto deadline = (opened_.empty() ? tick_start : opened_.begin()->second) + options_.tick_timeout;
      if (Clock::now() > deadline) {
        throw std::runtime_error("tick " + std::to_string(open_tick) + " did not complete within " +
                                 seconds(options_.tick_timeout) + peers_.waiting_for(world_, open_tick));
      }
      peers_.wait(std::chrono::milliseconds(1));
    }
  }

  /// Open roster: tick k opens once a host serves each of its arrivals. Meanwhile the last
  /// Tick goes out again and again, since a host that joined after it went out (events are
  /// volatile) sees no Tick otherwise, and learns the run's present from the first it sees.
  void await_arrival_hosts(core::Tick k) {
    std::string missing = world_.unserved_arrivals(k);
    if (missing.empty()) return;
    report_progress(k, true);
    const auto since = Clock::now();
    auto resent_at = since;
    while (!missing.empty()) {
      if (Clock::now() - since > options_.start_timeout) {
        throw std::runtime_error(
            "no host served vehicle(s) " + missing + " arriving at tick " + std::to_string(k) + " within " +
            seconds(options_.start_timeout) +
            " (is a yard-agent for each started before its arrival?); hosts: " + world_.participants());
      }
      if (Clock::now() - resent_at >= kRosterResendAfter) {
        resent_at = Clock::now();
        if (k > 0) world_.resend();
      }
      peers_.wait(std::chrono::milliseconds(1));
      missing = world_.unserved_arrivals(k);
    }
    roster_wait_ += Clock::now() - since;
  }

  /// Writes the tick about to open to RunOptions::progress_path, at most every 50 ms unless
  /// `now`; the file is replaced whole, so a reader never sees half a number.
  void report_progress(core::Tick k, bool now) {
    if (options_.progress_path.empty()) return;
    if (!now && Clock::now() - progress_at_ < std::chrono::milliseconds(50)) return;
    progress_at_ = Clock::now();
    const std::string partial = options_.progress_path + ".partial";
    {
      std::ofstream out(partial, std::ios::trunc);
      out << k << "\n";
      if (!out) throw std::runtime_error("cannot write progress file " + partial);
    }
    std::filesystem::rename(partial, options_.progress_path);
  }

  /// Every peer should see the end, or it would wait for a tick that never comes; a lost
  /// final Tick is sent again. A peer that already left does not hold the result back.
  void see_the_end(core::Tick k) {
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    auto resent_at = Clock::now();
    while (!peers_.finished(world_, k) && Clock::now() < deadline) {
      if (Clock::now() - resent_at >= peers_.resend_after()) {
        resent_at = Clock::now();
        world_.resend();
      }
      peers_.wait(std::chrono::milliseconds(1));
    }
    // Monitors do not answer: give them the final Tick before this participant goes.
    (void)world_.settle(std::chrono::seconds(2));
  }

  void report_incidents() {
    const auto& incidents = world_.summary().incidents;
    for (; reported_ < incidents.size(); ++reported_) {
      if (options_.on_incident) options_.on_incident(incidents[reported_]);
    }
  }

  static constexpr std::chrono::milliseconds kRosterResendAfter{100};
  World& world_;
  RunPeers& peers_;
  const RunOptions& options_;
  const bool paced_;
  Clock::duration roster_wait_{};
  Clock::time_point progress_at_;
  Clock::time_point started_;
  std::vector<double> tick_micros_;
  std::uint64_t stalled_ticks_ = 0;
  Clock::time_point looked_behind_at_;  ///< paced: the last World::resend_to_hosts_behind
  /// Paced: when each tick whose ground truth is still open began, for the deadline.
  std::map<core::Tick, Clock::time_point> opened_;
  std::size_t reported_ = 0;  ///< incidents passed to options.on_incident
};

}  // namespace

transport::BusOptions participant_options(const RunOptions& options, const transport::BusOptions& common,
                                          const std::string& label, transport::Role role, const std::string& identity) {
  transport::BusOptions o = common;
  o.label = label;
  o.role = role;
  if (!options.security.empty()) o.security = transport::security_files(options.security, identity);
  return o;
}

RunSummary run_in_process(const core::Yard& yard, const RunOptions& options) {
  transport::register_builtin_transports();
  transport::BusOptions bus_options = options.bus;
  const bool local = options.external_participants == 0;
  if (local && transport::transport_features(options.transport).needs_network) {
    bus_options.network = transport::InprocNetwork::create({options.shuffle_seed});
  }
  transport::BusOptions world_options =
      participant_options(options, bus_options, "world", transport::Role::world, "world");
  auto world_bus = transport::make_bus(options.transport, world_options);
  if (options.on_transport) options.on_transport(world_bus->describe());
  std::optional<TraceWriter> trace;
  if (options.trace != nullptr) trace.emplace(*options.trace);
  const WorldConfig config = world_config(options);
  World world(yard, *world_bus, config, trace ? &*trace : nullptr);
  auto peers = local ? local_peers(yard, options, *world_bus, bus_options) : process_peers(options, *world_bus);
  return RunLoop(world, *peers, options, config.paced).run();
}

}  // namespace yard::sim
