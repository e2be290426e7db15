#pragma once
/// Who the world's run loop (run.cpp) drives besides the world itself: the stations and
/// vehicle agents of this process, or nobody because they are other processes on the bus.
/// The loop is written once; what differs between the two is here.

#include <chrono>
#include <memory>
#include <string>

#include "yard/sim/run.hpp"
#include "yard/sim/world.hpp"

namespace yard::sim {

class RunPeers {
 public:
  virtual ~RunPeers() = default;
  /// Returns once everyone listens on every topic and has matched everyone, having started
  /// the world (its RunConfig out); throws naming who did not join within the start timeout.
  virtual void start(World& world) = 0;
  /// Lets the peers of this process decide tick k as far as they can: true once they did.
  virtual bool step(core::Tick k) = 0;
  /// After the final tick `k`: true once every peer has seen it.
  virtual bool finished(World& world, core::Tick k) = 0;
  /// Sends the peers' own part of the last ticks again, after a stall.
  virtual void resend() = 0;
  virtual void wait(std::chrono::milliseconds timeout) = 0;
  /// What tick k still waits for, appended to a tick-timeout error.
  [[nodiscard]] virtual std::string waiting_for(const World& world, core::Tick k) const = 0;
  /// The peers' own counts (re-plans, rejections, faults) added to the world's summary.
  virtual void add_to(RunSummary& summary) const = 0;
  /// How long a tick may make no progress before everyone sends again.
  [[nodiscard]] virtual std::chrono::milliseconds resend_after() const = 0;
  /// Lockstep tick times go into the summary (runs whose peers are other processes).
  [[nodiscard]] virtual bool measures_ticks() const = 0;
};

/// `common` with the participant's label and role, secured as `identity` when the run is
/// (options.security). Throws transport::TransportError for missing security files.
transport::BusOptions participant_options(const RunOptions& options, const transport::BusOptions& common,
                                          const std::string& label, transport::Role role, const std::string& identity);

/// Stations and vehicle agents in this process, each on a participant of its own made with
/// `bus_options` (the world's network, for inproc).
std::unique_ptr<RunPeers> local_peers(const core::Yard& yard, const RunOptions& options, transport::Bus& world_bus,
                                      const transport::BusOptions& bus_options);
/// Stations and vehicle agents in options.external_participants other processes.
std::unique_ptr<RunPeers> process_peers(const RunOptions& options, transport::Bus& world_bus);

/// Adds the faults injected below `bus` to `total`.
void add_faults(transport::FaultCounts& total, const transport::Bus& bus);
/// "N s", for error messages.
std::string seconds(std::chrono::milliseconds d);

}  // namespace yard::sim
