#pragma once
/// One five-hour scenario with every participant in this process: the world, the station
/// agents and the vehicle agents, each on its own participant of a Bus, under the lockstep
/// tick protocol. Over inproc (the default, for experiments) every sample arrives at once;
/// over a DDS backend the same code waits for each tick's samples, so the run also tests the
/// transport end to end. Thread-safe to call from several threads at once (inproc).

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "yard/core/orchestrated.hpp"
#include "yard/sim/summary.hpp"
#include "yard/sim/world.hpp"
#include "yard/transport/registry.hpp"

namespace yard::sim {

struct RunOptions {
  WorldConfig world;
  core::OrchestratedConfig orchestrated;
  std::ostream* trace = nullptr;              ///< JSON-lines trace, if wanted
  std::optional<std::uint64_t> shuffle_seed;  ///< deliver each batch in a shuffled order
  bool share_plans = true;                    ///< agents share one plan evaluation per tick
  std::string transport = "inproc";           ///< registry name of the backend
  transport::BusOptions bus;                  ///< domain and profile for DDS backends
  /// DDS Security: the PKI folder (deploy/security/make-pki.sh); empty: plain participants.
  /// The world is its identity "world"; in-process stations and vehicles "stations", "host-0".
  std::string security;
  std::chrono::milliseconds start_timeout{30'000};  ///< participants must match within this
  std::chrono::milliseconds tick_timeout{30'000};   ///< a tick must complete within this
  /// 0: stations and vehicle agents run in this process. N > 0: only the world runs here;
  /// stations and agents are N other processes (yard-station, yard-agent) on the same bus.
  int external_participants = 0;
  /// > 0: ticks are paced at `pace` times real time (1 = 2.236 s a tick) for deployment and
  /// hardware-in-the-loop; 0: as fast as the participants go.
  double pace = 0.0;
  /// When set, the tick about to open is written to this file (replaced whole, at most every
  /// 50 ms, and whenever the world waits for a host), for a launcher that starts each vehicle's
  /// agent shortly before its arrival (deploy/run-local.sh --per-vehicle).
  std::string progress_path;
  /// Paced runs: a vehicle whose state of the oldest open tick is this late is declared
  /// stopped (World::stop_silent) instead of failing the run after tick_timeout.
  std::chrono::milliseconds stop_after{5'000};
  /// Called with each incident (vehicles stopped or recovered, the world participant joining
  /// the domain again) as it happens, if set.
  std::function<void(const std::string&)> on_incident;
  /// Called once with the world participant's description (profile, domain, QoS), if set.
  std::function<void(const std::string&)> on_transport;
};

RunSummary run_in_process(const core::Yard& yard, const RunOptions& options);

}  // namespace yard::sim
