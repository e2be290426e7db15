#include "bay_handovers.hpp"

#include <algorithm>

#include "yard/core/station_rules.hpp"

namespace yard::core {

std::vector<std::vector<BayHandover>> charging_handovers(const Yard& yard, const std::vector<VehicleState>& vehicles,
                                                         Tick now) {
  std::vector<std::vector<BayHandover>> by_station(yard.stations().size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleState& v = vehicles[i];
    if (!is_inside(v) || v.station >= yard.stations().size()) continue;
    if (yard.station(v.station).kind != StationKind::charging) continue;
    // The world ends a charge max(need, 1) ticks after it starts (World::start_task).
    const Tick end = v.task_done ? now : std::max(now, v.status_since + std::max<Tick>(v.charge_remaining, 1));
    by_station[v.station].push_back({i, v.station, end, v.task_done});
  }
  for (auto& handovers : by_station) {
    std::sort(handovers.begin(), handovers.end(), [&](const BayHandover& a, const BayHandover& b) {
      if (a.occupant_done != b.occupant_done) return a.occupant_done;
      if (a.charge_end != b.charge_end) return a.charge_end < b.charge_end;
      return vehicles[a.occupant].vehicle < vehicles[b.occupant].vehicle;
    });
  }
  return by_station;
}

std::vector<BayHandover> offered_handovers(const std::vector<std::vector<BayHandover>>& by_station,
                                           const std::vector<std::size_t>& covered,
                                           const std::vector<VehicleState>& vehicles, Tick now) {
  std::vector<BayHandover> offered;
  for (std::size_t x = 0; x < by_station.size() && x < covered.size(); ++x) {
    if (covered[x] >= by_station[x].size()) continue;
    const BayHandover& h = by_station[x][covered[x]];
    if (!h.occupant_done && h.charge_end > now && vehicles[h.occupant].path.empty()) offered.push_back(h);
  }
  std::sort(offered.begin(), offered.end(), [](const BayHandover& a, const BayHandover& b) {
    return a.charge_end != b.charge_end ? a.charge_end < b.charge_end : a.station < b.station;
  });
  return offered;
}

std::optional<Departure> plan_departure(const Yard& yard, PathQuery query, const BayHandover& handover, Tick now,
                                        SpaceTimeAStar& astar, ReservationTable& table, std::size_t& expansions) {
  const Tick wait_inside = handover.charge_end - now;
  if (wait_inside < 0 || query.horizon - wait_inside < 2) return std::nullopt;
  query.start_tick = handover.charge_end;  // first on the road the tick after
  query.horizon -= wait_inside;
  // Admission there is certain (the place is counted), but not at once.
  query.earliest_inside = 0;
  query.admission_certain = false;
  const PathPlan way = astar.plan(yard, query, table);
  expansions += way.expansions;
  if (!way.reached) return std::nullopt;
  SpaceTimeAStar::reserve(query, way, table);
  Departure departure;
  departure.from_now = way;
  departure.from_now.cells.insert(departure.from_now.cells.begin(), static_cast<std::size_t>(wait_inside + 1), -1);
  const auto first_road = std::find_if(way.cells.begin(), way.cells.end(), [](int cell) { return cell >= 0; });
  departure.on_road = handover.charge_end + 1 + static_cast<Tick>(first_road - way.cells.begin());
  return departure;
}

}  // namespace yard::core
