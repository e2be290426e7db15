#pragma once
// Records the snapshot of every tick of a real in-process run through a passive listener
// participant on the same in-memory network, so that benchmarks re-plan real yard states.

#include <vector>

#include "yard/agent/vehicle_host.hpp"
#include "yard/sim/world.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/inproc_bus.hpp"

namespace yard::bench {

inline std::vector<core::Snapshot> record_snapshots(const core::Yard& yard, sim::WorldConfig config) {
  auto network = transport::InprocNetwork::create();
  auto world_bus = network->join();
  auto station_bus = network->join();
  auto vehicle_bus = network->join();
  auto listener_bus = network->join();
  sim::World world(yard, *world_bus, config, nullptr);
  std::vector<core::StationId> all;
  for (std::size_t i = 0; i < yard.stations().size(); ++i) all.push_back(static_cast<core::StationId>(i));
  station::StationHost stations(yard, *station_bus, all);
  agent::VehicleHostConfig host;
  host.policy.policy = config.policy;
  agent::VehicleHost vehicles(yard, *vehicle_bus, host);
  transport::LockstepInbox listener(*listener_bus, yard);
  std::vector<core::Snapshot> snapshots;
  world.start();
  for (core::Tick k = 0;; ++k) {
    world.begin_tick(k);
    listener.poll();
    snapshots.push_back(listener.snapshot(yard, k));
    listener.forget_before(k);
    stations.step(k);
    vehicles.step(k);
    if (world.end_tick(k)) break;
  }
  return snapshots;
}

/// The snapshot with a re-plan forced: one vehicle's plan marked blocked.
inline core::Snapshot forcing_replan(core::Snapshot s) {
  if (!s.vehicles.empty()) s.vehicles.front().plan_blocked = true;
  return s;
}

}  // namespace yard::bench
