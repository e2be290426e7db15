#include "yard/sim/run.hpp"

#include <stdexcept>

#include "yard/agent/vehicle_host.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/inproc_bus.hpp"

namespace yard::sim {

RunSummary run_in_process(const core::Yard& yard, const RunOptions& options) {
  auto network = transport::InprocNetwork::create({options.shuffle_seed});
  auto world_bus = network->join();
  auto station_bus = network->join();
  auto vehicle_bus = network->join();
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

  world.start();
  core::Tick k = 0;
  for (;; ++k) {
    world.begin_tick(k);
    // In one process every sample is delivered at once, so a participant that cannot step
    // is a protocol bug, not a slow peer.
    if (!stations.step(k) || !vehicles.step(k)) {
      throw std::logic_error("[yard::sim::run_in_process] a participant could not decide tick " + std::to_string(k));
    }
    if (world.end_tick(k)) break;
  }
  world.finish(k);
  stations.step(k + 1);
  vehicles.step(k + 1);
  RunSummary summary = world.summary();
  summary.replans = vehicles.replans();
  return summary;
}

}  // namespace yard::sim
