#include "yard/core/isolated.hpp"

#include <stdexcept>

#include "yard/core/assignment.hpp"
#include "yard/core/motion.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {
namespace {

// Right of way into a contested cell, by where the competitor comes from relative to that
// cell: from the south first (the northbound column), then west (lanes), north, east.
int right_of_way_rank(Direction from_side) {
  switch (from_side) {
    case Direction::south:
      return 0;
    case Direction::west:
      return 1;
    case Direction::north:
      return 2;
    case Direction::east:
      return 3;
  }
  return 4;
}

std::uint64_t station_bit(StationId s) {
  return std::uint64_t{1} << s;
}

}  // namespace

IsolatedView::IsolatedView(const Yard& yard, const Snapshot& snapshot, Model model)
    : yard_(yard),
      snapshot_(snapshot),
      model_(model),
      vehicles_(vehicles_at_tick(yard, snapshot)),
      occupied_(static_cast<std::size_t>(yard.cell_count()), kNobody) {
  for (const auto& v : snapshot.vehicles) {
    if (is_stale(snapshot, v.vehicle)) continue;
    if (is_on_road(v) && yard.contains(v.cell)) occupied_[static_cast<std::size_t>(yard.index(v.cell))] = v.vehicle;
  }
  // The stale-peer rule (docs/design.md, section 5): a stale vehicle may be on any cell it could have reached.
  for (const auto& v : snapshot.vehicles) {
    if (!is_stale(snapshot, v.vehicle)) continue;
    for (int cell : stale_cells(yard, v)) occupied_[static_cast<std::size_t>(cell)] = v.vehicle;
  }
}

int IsolatedView::rank_from(int cell, int from_cell) const {
  // Off the road (bay, outside): yields to every road vehicle.
  if (from_cell < 0) return 5;
  if (model_ == Model::paper && from_cell == yard_.index(yard_.entrance())) return -1;
  const Cell target = yard_.cell(cell);
  for (Direction d : kDirections) {
    if (yard_.contains(step(target, d)) && yard_.index(step(target, d)) == from_cell) return right_of_way_rank(d);
  }
  return 5;
}

bool IsolatedView::may_enter(int cell, int from_cell, VehicleId self) const {
  if (on_cell(cell) != kNobody) return false;
  const Cell target = yard_.cell(cell);
  const int my_rank = rank_from(cell, from_cell);
  for (Direction d : kDirections) {
    const Cell side = step(target, d);
    if (!yard_.contains(side)) continue;
    const int side_index = yard_.index(side);
    const VehicleId other = on_cell(side_index);
    if (other == kNobody || other == self) continue;
    if (yard_.move(side_index, opposite(d)) != cell) continue;  // it cannot drive in here
    if (rank_from(cell, side_index) < my_rank) return false;
  }
  return true;
}

StationId IsolatedView::choose_target(const VehicleState& v, int from_cell) const {
  if (!v.failed_inspection && v.remaining == 0) return kToExit;
  std::vector<StationKind> kinds = v.failed_inspection ? std::vector<StationKind>{} : eligible_kinds(v.remaining);
  auto nearest = [&](const std::vector<StationKind>& wanted) {
    StationId best = kNoStation;
    int best_distance = kUnreachable;
    for (std::size_t i = 0; i < yard_.stations().size(); ++i) {
      const auto id = static_cast<StationId>(i);
      if ((v.tried_stations & station_bit(id)) != 0) continue;
      bool wanted_kind = false;
      for (StationKind k : wanted) wanted_kind = wanted_kind || yard_.station(id).kind == k;
      if (!wanted_kind) continue;
      const int d = yard_.distance_to_gate(id, from_cell);
      if (d < best_distance) {
        best_distance = d;
        best = id;
      }
    }
    return best;
  };
  const StationId task = nearest(kinds);
  return task != kNoStation ? task : nearest({StationKind::parking});
}

int IsolatedView::next_hop(int from_cell, StationId target) const {
  const auto& field = yard_.distance_field(target);
  int best = -1;
  int best_distance = field[static_cast<std::size_t>(from_cell)];
  for (Direction d : kDirections) {
    const int next = yard_.move(from_cell, d);
    if (next >= 0 && field[static_cast<std::size_t>(next)] < best_distance) {
      best_distance = field[static_cast<std::size_t>(next)];
      best = next;
    }
  }
  return best;
}

VehicleState IsolatedView::leave_station(const VehicleState& v) const {
  // Vehicles done at the same station leave one at a time, lowest id first.
  for (const auto& other : vehicles_) {
    if (other.vehicle < v.vehicle && other.station == v.station && is_inside(other) && other.task_done &&
        other.status != VehicleStatus::failed_inspection) {
      return advance_vehicle(yard_, snapshot_, v, kOffRoad);
    }
  }
  const int exit_cell = yard_.index(yard_.station(v.station).exit);
  if (!may_enter(exit_cell, -1, v.vehicle)) return advance_vehicle(yard_, snapshot_, v, kOffRoad);
  VehicleState w = v;
  w.tried_stations = 0;  // a new lap: every station may have room again
  w.assignment = choose_target(w, exit_cell);
  return advance_vehicle(yard_, snapshot_, w, yard_.cell(exit_cell));
}

VehicleState IsolatedView::drive(VehicleState v) const {
  const Tick k = snapshot_.tick;
  const int here = yard_.index(v.cell);
  if (v.cell == yard_.exit() && v.remaining == 0 && !v.failed_inspection) {
    return advance_vehicle(yard_, snapshot_, v, kOffRoad);
  }
  if (v.assignment == kNoStation) v.assignment = choose_target(v, here);
  if (v.assignment < yard_.stations().size() && v.cell == yard_.station(v.assignment).gate) {
    std::int16_t bay = -1;
    if (admits(snapshot_.stations[v.assignment], v.vehicle, &bay)) {
      v.status = VehicleStatus::at_gate;
      v.station = v.assignment;
      return advance_vehicle(yard_, snapshot_, v, kOffRoad);
    }
    // A silent station (stale, paced runs) has not said "full": wait for it to speak again.
    if (v.entry_request == v.assignment && v.request_since <= k - 2 && !is_stale_station(snapshot_, v.assignment)) {
      v.tried_stations |= station_bit(v.assignment);  // full: drive on
      v.assignment = choose_target(v, here);
    } else {
      VehicleState out = advance_vehicle(yard_, snapshot_, v, v.cell);
      if (out.entry_request != v.assignment) {
        out.entry_request = v.assignment;
        out.request_since = k;
      }
      return out;
    }
  }
  if (v.assignment == kNoStation) {  // every parking was full too
    v.tick = k;
    v.status = VehicleStatus::stranded;
    v.status_since = k;
    v.entry_request = kNoStation;
    v.station = kNoStation;  // on the road, at no station
    return v;
  }
  const int hop = next_hop(here, v.assignment);
  Cell next = v.cell;
  if (hop >= 0 && may_enter(hop, here, v.vehicle)) next = yard_.cell(hop);
  VehicleState out = advance_vehicle(yard_, snapshot_, v, next);
  StationId want = kNoStation;
  if (out.assignment < yard_.stations().size()) {
    const int gate = yard_.index(yard_.station(out.assignment).gate);
    const int now = yard_.index(out.cell);
    if (now == gate || next_hop(now, out.assignment) == gate) want = out.assignment;
  }
  if (want != out.entry_request) {
    out.entry_request = want;
    out.request_since = k;
  }
  return out;
}

VehicleState IsolatedView::decide(VehicleId id) const {
  const VehicleState* found = find_vehicle(vehicles_, id);
  if (found == nullptr) {
    throw std::out_of_range("[yard::core::IsolatedView::decide] no vehicle [" + std::to_string(id) + "] at tick " +
                            std::to_string(snapshot_.tick));
  }
  const VehicleState& v = *found;
  switch (v.status) {
    case VehicleStatus::waiting_outside: {
      const VehicleState* head = outside_queue_head(vehicles_);
      const int entrance = yard_.index(yard_.entrance());
      if (head != nullptr && head->vehicle == id && on_cell(entrance) == kNobody) {
        VehicleState w = v;
        w.assignment = choose_target(w, entrance);
        return advance_vehicle(yard_, snapshot_, w, yard_.entrance());
      }
      return advance_vehicle(yard_, snapshot_, v, kOffRoad);
    }
    case VehicleStatus::in_station:
    case VehicleStatus::parked:
      if (v.task_done) return leave_station(v);
      return advance_vehicle(yard_, snapshot_, v, kOffRoad);
    case VehicleStatus::driving:
    case VehicleStatus::at_gate:
      return drive(v);
    case VehicleStatus::exited:
    case VehicleStatus::failed_inspection:
    case VehicleStatus::stranded:
      break;
  }
  VehicleState same = v;
  same.tick = snapshot_.tick;
  return same;
}

}  // namespace yard::core
