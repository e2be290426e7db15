#include "yard/core/station_rules.hpp"

#include <algorithm>

namespace yard::core {

bool legal_step(const Yard& yard, const VehicleState& before, const VehicleState& after) {
  const bool on_road_before = is_on_road(before);
  const bool on_road_now = is_on_road(after);
  const auto stations = yard.stations().size();
  if (on_road_before && on_road_now) return before.cell == after.cell || yard.can_move(before.cell, after.cell);
  if (on_road_before && is_inside(after)) {
    return after.station < stations && before.cell == yard.station(after.station).gate;
  }
  if (is_inside(before) && after.status == VehicleStatus::stranded && after.station == before.station) return true;
  if (is_inside(before) && on_road_now) {
    return before.station < stations && after.cell == yard.station(before.station).exit;
  }
  if (before.status == VehicleStatus::waiting_outside && on_road_now) return after.cell == yard.entrance();
  if (on_road_before && after.status == VehicleStatus::exited) return before.cell == yard.exit();
  if (is_inside(before) && is_inside(after)) return before.station == after.station;
  return true;
}

bool legal_first_state(const Yard& yard, const VehicleState& first) {
  return first.status == VehicleStatus::waiting_outside || (is_on_road(first) && first.cell == yard.entrance());
}

StationStatus next_station_status(const Yard& yard, StationId id, const StationStatus& previous,
                                  const std::vector<VehicleState>& vehicles, Tick tick) {
  const Station& station = yard.station(id);
  StationStatus next;
  next.station = id;
  next.tick = tick;
  next.capacity = static_cast<std::uint16_t>(station.capacity);
  std::vector<bool> bay_taken(station.bays.size(), false);
  auto take_bay = [&](std::int16_t bay) {
    if (bay >= 0 && static_cast<std::size_t>(bay) < bay_taken.size()) bay_taken[static_cast<std::size_t>(bay)] = true;
  };
  for (const auto& v : vehicles) {
    if (v.station == id && is_inside(v)) {
      next.occupants.push_back({v.vehicle, v.bay});
      take_bay(v.bay);
    }
  }
  auto asking = [&](VehicleId vehicle) {
    const VehicleState* v = find_vehicle(vehicles, vehicle);
    return v != nullptr && v->entry_request == id && !is_inside(*v);
  };
  for (const auto& a : previous.admitted) {
    if (asking(a.vehicle)) {
      next.admitted.push_back(a);
      take_bay(a.bay);
    }
  }
  for (const auto& v : vehicles) {
    if (v.entry_request != id || is_inside(v) || admits(next, v.vehicle)) continue;
    if (next.occupants.size() + next.admitted.size() >= static_cast<std::size_t>(station.capacity)) break;
    const auto free_bay = std::find(bay_taken.begin(), bay_taken.end(), false);
    if (free_bay == bay_taken.end()) break;
    const auto bay = static_cast<std::int16_t>(free_bay - bay_taken.begin());
    *free_bay = true;
    next.admitted.push_back({v.vehicle, bay});
  }
  std::sort(next.admitted.begin(), next.admitted.end(),
            [](const auto& a, const auto& b) { return a.vehicle < b.vehicle; });
  return next;
}

}  // namespace yard::core
