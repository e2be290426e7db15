#pragma once
// Hand-made vehicle states and events for unit tests of the planners and station rules.

#include "yard/core/messages.hpp"
#include "yard/core/snapshot.hpp"

namespace yard::test {

/// Vehicle `id` driving on `cell` at `tick`, its status unchanged for a while.
inline core::VehicleState driving(core::VehicleId id, core::Cell cell, core::Tick tick) {
  core::VehicleState v;
  v.vehicle = id;
  v.tick = tick;
  v.cell = cell;
  v.status = core::VehicleStatus::driving;
  v.status_since = tick - 3;
  return v;
}

/// Vehicle `id` in bay `bay` of `station` at `tick`; parked when the station is parking.
inline core::VehicleState inside(const core::Yard& yard, core::VehicleId id, core::StationId station, std::int16_t bay,
                                 core::Tick tick) {
  core::VehicleState v;
  v.vehicle = id;
  v.tick = tick;
  v.status = yard.station(station).kind == core::StationKind::parking ? core::VehicleStatus::parked
                                                                      : core::VehicleStatus::in_station;
  v.station = station;
  v.bay = bay;
  v.cell = yard.station(station).bays[static_cast<std::size_t>(bay)];
  v.status_since = tick - 10;
  return v;
}

inline core::Arrival arrival(core::VehicleId id, core::Tick tick, std::uint64_t run_id = 0) {
  core::Arrival a;
  a.vehicle = id;
  a.tick = tick;
  a.charge_need = 40;
  a.trust_micro = 1'000'000;
  a.run_id = run_id;
  return a;
}

/// The canonical snapshot of tick k from these states of k-1 and arrivals of k.
inline core::Snapshot snapshot_at(const core::Yard& yard, core::Tick k, std::vector<core::VehicleState> vehicles,
                                  std::vector<core::Arrival> arrivals = {}) {
  core::Snapshot s;
  s.tick = k;
  s.vehicles = std::move(vehicles);
  s.arrivals = std::move(arrivals);
  core::canonicalize(s, yard);
  return s;
}

}  // namespace yard::test
