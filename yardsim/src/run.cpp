#include "yard/sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <thread>

#include "yard/agent/vehicle_host.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/builtin.hpp"
#include "yard/transport/inproc_bus.hpp"

namespace yard::sim {
namespace {

using Clock = std::chrono::steady_clock;
/// How long a tick may stall before the world sends its events again (as hosts do, see
/// transport::DriveOptions::resend_after).
constexpr std::chrono::milliseconds kResendAfter{500};

std::string seconds(std::chrono::milliseconds d) {
  return std::to_string(d.count() / 1000) + " s";
}

/// Fills the tick-time percentiles of `summary` from per-tick wall times (microseconds).
void tick_percentiles(std::vector<double> micros, RunSummary& summary) {
  if (micros.empty()) return;
  std::sort(micros.begin(), micros.end());
  summary.tick_p50_ms = micros[micros.size() / 2] / 1000.0;
  summary.tick_p99_ms = micros[static_cast<std::size_t>(0.99 * static_cast<double>(micros.size() - 1))] / 1000.0;
}

void add_faults(transport::FaultCounts& total, const transport::Bus& bus) {
  const auto c = transport::fault_counts(bus);
  total.received += c.received;
  total.dropped += c.dropped;
  total.duplicated += c.duplicated;
  total.reordered += c.reordered;
  total.delayed += c.delayed;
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

}  // namespace

/// The world alone; stations and agents are other processes on the bus.
RunSummary run_world(const core::Yard& yard, const RunOptions& options) {
  transport::BusOptions bus_options = options.bus;
  bus_options.label = "world";
  auto world_bus = transport::make_bus(options.transport, bus_options);
  if (options.on_transport) options.on_transport(world_bus->describe());
  std::optional<TraceWriter> trace;
  if (options.trace != nullptr) trace.emplace(*options.trace);
  WorldConfig config = options.world;
  config.participants = static_cast<std::uint32_t>(options.external_participants);
  config.paced = options.pace > 0.0;
  if (config.paced) {
    // --stop-after in ticks of the clock: a station's silence holds up no tick, so the wall
    // clock of an open tick cannot measure it as it does for vehicles.
    const double tick_ms = static_cast<double>(core::kTickMilliseconds) / options.pace;
    const double stop_ms = std::chrono::duration<double, std::milli>(options.stop_after).count();
    config.station_stop_ticks = std::max<core::Tick>(1, static_cast<core::Tick>(std::ceil(stop_ms / tick_ms)));
  }
  World world(yard, *world_bus, config, trace ? &*trace : nullptr);
  const auto start_deadline = Clock::now() + options.start_timeout;
  world.start();  // RunConfig is transient-local: processes joining later still get it
  auto announced_at = Clock::now();
  while (!world.all_joined()) {
    if (Clock::now() - announced_at > kResendAfter) {  // in case a participant lost it
      announced_at = Clock::now();
      world_bus->publish(world.run_config());
    }
    if (Clock::now() > start_deadline) {
      throw std::runtime_error("not every station and agent process joined within " + seconds(options.start_timeout) +
                               " over " + options.transport + ": expected " +
                               std::to_string(options.external_participants) +
                               " and all matched both ways, joined: " + world.participants());
    }
    world_bus->wait(std::chrono::milliseconds(10));
  }
  core::Tick k = 0;
  const auto started = Clock::now();
  std::vector<double> tick_micros;
  std::uint64_t stalled_ticks = 0;
  // Paced: when each tick whose ground truth is still open began, for the deadline.
  std::map<core::Tick, Clock::time_point> opened;
  std::size_t reported = 0;  // incidents passed to options.on_incident
  for (;; ++k) {
    pace_tick(options.pace, started, k);
    const auto tick_start = Clock::now();
    world.begin_tick(k);
    opened.emplace(k, tick_start);
    std::optional<bool> over;
    auto resent_at = tick_start;
    auto report_incidents = [&] {
      const auto& incidents = world.summary().incidents;
      for (; reported < incidents.size(); ++reported) {
        if (options.on_incident) options.on_incident(incidents[reported]);
      }
    };
    while (!(over = world.try_end_tick(k))) {
      report_incidents();
      // Paced, the clock opens the next tick whether or not this one is complete; whoever is
      // late is stale in it (the stale-peer rule, docs/design.md, section 5).
      if (config.paced && Clock::now() >= due(options.pace, started, k + 1)) break;
      opened.erase(opened.begin(), opened.lower_bound(world.oldest_open_tick()));
      const core::Tick open_tick = opened.empty() ? k : opened.begin()->first;
      if (config.paced && !opened.empty() && Clock::now() - opened.begin()->second > options.stop_after) {
        // Its host is gone or hopelessly late: a stopped obstacle, not a reason to give up.
        (void)world.stop_silent(open_tick);
        continue;
      }
      const auto deadline = (opened.empty() ? tick_start : opened.begin()->second) + options.tick_timeout;
      // A host still deciding k lacks an event or Tick k itself; one that has decided it is
      // resending its own states meanwhile (transport::DriveOptions::resend).
      if (Clock::now() - resent_at > kResendAfter) {
        if (resent_at == tick_start) ++stalled_ticks;
        resent_at = Clock::now();
        world.resend();
      }
      if (Clock::now() > deadline) {
        const auto missing = world.missing_states(open_tick);
        const auto behind = world.hosts_behind(open_tick);
        throw std::runtime_error("tick " + std::to_string(open_tick) + " did not complete within " +
                                 seconds(options.tick_timeout) +
                                 (behind.empty() ? std::string() : "; no word from " + behind) +
                                 (missing.empty() ? std::string() : "; no state from vehicle(s) " + missing) +
                                 " (is every yard-agent and yard-station process still running?)");
      }
      world_bus->wait(std::chrono::milliseconds(1));
    }
    report_incidents();
    if (!over) continue;  // paced, and tick k is late
    tick_micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - tick_start).count());
    if (*over) break;
  }
  world.finish(k);
  // Every host should see the end, or it would wait for a tick that never comes; a lost final
  // Tick is sent again. A host that already left does not hold the result back.
  const auto end_deadline = Clock::now() + std::chrono::seconds(5);
  auto resent_at = Clock::now();
  while (!world.all_finished() && Clock::now() < end_deadline) {
    if (Clock::now() - resent_at > kResendAfter) {
      resent_at = Clock::now();
      world.resend();
    }
    world_bus->wait(std::chrono::milliseconds(5));
  }
  RunSummary summary = world.summary();
  summary.stalled_ticks = stalled_ticks;
  add_faults(summary.faults, *world_bus);
  tick_percentiles(std::move(tick_micros), summary);
  return summary;
}

RunSummary run_in_process(const core::Yard& yard, const RunOptions& options) {
  if (options.external_participants > 0) {
    transport::register_builtin_transports();
    return run_world(yard, options);
  }
  transport::register_builtin_transports();
  transport::BusOptions bus_options = options.bus;
  if (transport::transport_features(options.transport).needs_network) {
    bus_options.network = transport::InprocNetwork::create({options.shuffle_seed});
  }
  auto labelled = [&](const char* label) {
    transport::BusOptions o = bus_options;
    o.label = label;
    return transport::make_bus(options.transport, o);
  };
  auto world_bus = labelled("world");
  auto station_bus = labelled("stations");
  auto vehicle_bus = labelled("vehicles");
  // In one process over inproc, a round without progress means a sample is lost for good (only
  // fault injection does that): send again at once. Over DDS it may still be on its way.
  const auto resend_after =
      transport::transport_features(options.transport).needs_network ? std::chrono::milliseconds(0) : kResendAfter;
  if (options.on_transport) options.on_transport(world_bus->describe());
  std::optional<TraceWriter> trace;
  if (options.trace != nullptr) trace.emplace(*options.trace);
  World world(yard, *world_bus, options.world, trace ? &*trace : nullptr);
  std::vector<core::StationId> all;
  for (std::size_t i = 0; i < yard.stations().size(); ++i) all.push_back(static_cast<core::StationId>(i));
  station::StationHost stations(yard, *station_bus, all);
  agent::VehicleHostConfig host;
  host.policy.policy = options.world.policy;
  host.policy.orchestrated = options.orchestrated;
  host.share_plans = options.share_plans;
  agent::VehicleHost vehicles(yard, *vehicle_bus, host);

  // No event of tick 0 may go out before every participant listens on every topic, and no
  // reader may still be unaware of a writer it will hear from.
  constexpr std::size_t kParticipants = 3;
  auto matched = [&](const transport::Bus& bus) {
    return bus.matched_readers() >= kParticipants && bus.matched_writers() >= kParticipants;
  };
  auto counts = [](const transport::Bus& bus) {
    return std::to_string(bus.matched_readers()) + "/" + std::to_string(bus.matched_writers());
  };
  const auto start_deadline = Clock::now() + options.start_timeout;
  while (!matched(*world_bus) || !matched(*station_bus) || !matched(*vehicle_bus)) {
    if (Clock::now() > start_deadline) {
      throw std::runtime_error("participants did not discover each other within " + seconds(options.start_timeout) +
                               " over " + options.transport + ": matched readers/writers world " + counts(*world_bus) +
                               ", stations " + counts(*station_bus) + ", vehicles " + counts(*vehicle_bus) + " of " +
                               std::to_string(kParticipants));
    }
    world_bus->wait(std::chrono::milliseconds(10));
  }

  world.start();
  core::Tick k = 0;
  const auto started = Clock::now();
  std::uint64_t stalled_ticks = 0;
  for (;; ++k) {
    pace_tick(options.pace, started, k);
    world.begin_tick(k);
    bool stations_done = false;
    bool vehicles_done = false;
    std::optional<bool> over;
    const auto deadline = Clock::now() + options.tick_timeout;
    auto resent_at = Clock::now();
    bool stalled = false;
    while (true) {
      if (!stations_done) stations_done = stations.step(k);
      if (!vehicles_done) vehicles_done = vehicles.step(k);
      if (stations_done && vehicles_done) {
        over = world.try_end_tick(k);
        if (over) break;
      }
      if (Clock::now() > deadline) {
        throw std::runtime_error(
            "tick " + std::to_string(k) + " did not complete within " + seconds(options.tick_timeout) + " over " +
            options.transport + ": stations " + (stations_done ? "done" : "waiting") + ", vehicles " +
            (vehicles_done ? "done" : "waiting") + ", missing vehicle states: " + world.missing_states(k) +
            "; hosts: " + world.participants());
      }
      if (Clock::now() - resent_at >= resend_after) {  // a round without progress, as between processes
        if (!stalled) ++stalled_ticks;
        stalled = true;
        resent_at = Clock::now();
        world.resend();
        stations.resend();
        vehicles.resend();
      }
      transport::Bus& slowest = !stations_done ? *station_bus : !vehicles_done ? *vehicle_bus : *world_bus;
      slowest.wait(std::chrono::milliseconds(1));
    }
    if (*over) break;
  }
  world.finish(k);
  // Let the agents see the final tick; over DDS it may take a moment, never forever.
  const auto end_deadline = Clock::now() + std::chrono::seconds(5);
  bool stations_stopped = false;
  bool vehicles_stopped = false;
  while (!(stations_stopped && vehicles_stopped) && Clock::now() < end_deadline) {
    if (!stations_stopped) stations_stopped = stations.step(k + 1);
    if (!vehicles_stopped) vehicles_stopped = vehicles.step(k + 1);
    if (!(stations_stopped && vehicles_stopped)) {
      world.resend();  // the final Tick, in case a participant lost it
      vehicle_bus->wait(std::chrono::milliseconds(1));
    }
  }
  RunSummary summary = world.summary();
  summary.replans = vehicles.replans();
  summary.stalled_ticks = stalled_ticks;
  summary.rejected += stations.rejections();
  summary.rejected += vehicles.rejections();
  for (const auto* bus : {world_bus.get(), station_bus.get(), vehicle_bus.get()}) add_faults(summary.faults, *bus);
  return summary;
}

}  // namespace yard::sim
