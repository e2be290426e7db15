#include "yard/core/station_rules.hpp"

#include <algorithm>

namespace yard::core {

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
