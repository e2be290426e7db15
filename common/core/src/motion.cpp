#include "yard/core/motion.hpp"

#include "yard/core/station_rules.hpp"

namespace yard::core {

VehicleState advance_vehicle(const Yard& yard, const Snapshot& s, const VehicleState& v, Cell next) {
  const Tick k = s.tick;
  VehicleState out = v;
  out.tick = k;
  auto set_status = [&](VehicleStatus status, StationId station) {
    if (status != out.status || station != out.station) out.status_since = k;
    out.status = status;
    out.station = station;
  };
  std::int16_t bay = -1;
  if (v.status == VehicleStatus::at_gate && v.station < s.stations.size() &&
      admits(s.stations[v.station], v.vehicle, &bay) && bay >= 0 &&
      static_cast<std::size_t>(bay) < yard.station(v.station).bays.size()) {
    const Station& station = yard.station(v.station);
    out.cell = station.bays[static_cast<std::size_t>(bay)];
    out.bay = bay;
    out.task_done = false;
    out.assignment = kNoStation;
    out.entry_request = kNoStation;
    out.path.clear();
    out.plan_blocked = false;
    VehicleStatus status = VehicleStatus::in_station;
    if (station.kind == StationKind::parking) {
      status = v.failed_inspection ? VehicleStatus::failed_inspection : VehicleStatus::parked;
    }
    set_status(status, v.station);
    return out;
  }
  if (!next.on_grid()) {
    if (is_on_road(v) && v.cell == yard.exit()) {
      out.cell = kOffRoad;
      out.path.clear();
      out.entry_request = kNoStation;
      out.assignment = kNoStation;
      set_status(VehicleStatus::exited, kNoStation);
    } else if (v.status == VehicleStatus::at_gate) {
      out.plan_blocked = true;  // the station did not admit as planned: stay, re-plan
    }
    return out;
  }
  if (is_inside(v) || v.status == VehicleStatus::waiting_outside) {
    out.task_done = false;
    out.bay = -1;
  }
  out.cell = next;
  StationId at = kNoStation;
  if (out.assignment < yard.stations().size() && yard.station(out.assignment).gate == next) at = out.assignment;
  set_status(at != kNoStation ? VehicleStatus::at_gate : VehicleStatus::driving, at);
  return out;
}

void update_entry_request(const Yard& yard, VehicleState& v, Tick tick) {
  StationId want = kNoStation;
  if (v.assignment < yard.stations().size() && is_on_road(v)) {
    const Cell gate = yard.station(v.assignment).gate;
    if (v.cell == gate || (!v.path.empty() && v.path.front() == gate)) want = v.assignment;
  }
  if (want != v.entry_request) {
    v.entry_request = want;
    v.request_since = tick;
  }
}

bool entering_now(const Snapshot& s, const VehicleState& v) {
  return v.status == VehicleStatus::at_gate && v.station < s.stations.size() &&
         admits(s.stations[v.station], v.vehicle);
}

VehicleState follow_path(const Yard& yard, const Snapshot& s, const VehicleState& v) {
  VehicleState w = v;
  Cell next = is_on_road(v) ? v.cell : kOffRoad;
  if (!w.path.empty()) {
    next = w.path.front();
    w.path.erase(w.path.begin());
  }
  if (is_inside(v) && !v.task_done && next.on_grid()) {
    // A way out planned for after the task (its end known ahead) when the task has not
    // ended, as after a completion heard late in a paced run: stay, and plan again once done.
    w.path.clear();
    w.plan_blocked = true;
    next = kOffRoad;
  }
  VehicleState out = advance_vehicle(yard, s, w, next);
  update_entry_request(yard, out, s.tick);
  return out;
}

VehicleState take_planned_path(const Yard& yard, const Snapshot& s, const VehicleState& current, VehicleState planned,
                               const PathPlan& plan) {
  planned.path.clear();
  Cell next = is_on_road(current) ? current.cell : kOffRoad;
  for (std::size_t c = 0; c < plan.cells.size(); ++c) {
    const Cell cell = plan.cells[c] >= 0 ? yard.cell(plan.cells[c]) : kOffRoad;
    if (c == 0)
      next = cell;
    else
      planned.path.push_back(cell);
  }
  planned.plan_blocked = !plan.reached;
  VehicleState out = advance_vehicle(yard, s, planned, next);
  update_entry_request(yard, out, s.tick);
  return out;
}

void reserve_committed_path(const Yard& yard, const VehicleState& vehicle, Tick tick, ReservationTable& table) {
  int last = is_on_road(vehicle) ? yard.index(vehicle.cell) : -1;
  if (last >= 0) table.reserve(last, tick - 1, vehicle.vehicle);
  Tick t = tick;
  for (const Cell& c : vehicle.path) {
    if (c.on_grid()) {
      last = yard.index(c);
      table.reserve(last, t, vehicle.vehicle);
    } else if (last >= 0) {
      table.reserve(last, t, vehicle.vehicle);
      return;
    }
    ++t;
  }
  if (last >= 0) table.hold(last, t - 1, vehicle.vehicle);
}

}  // namespace yard::core
