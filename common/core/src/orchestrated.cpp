#include "yard/core/orchestrated.hpp"

#include <algorithm>

#include "yard/core/assignment.hpp"
#include "yard/core/motion.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {
namespace {

bool triggers_replan(const Snapshot& s, const std::vector<VehicleState>& vehicles) {
  // A stale vehicle holds still instead of following its path: nobody may count on it.
  if (!s.arrivals.empty() || !s.completions.empty() || !s.failures.empty() || !s.stale.empty()) return true;
  for (const auto& v : s.vehicles) {
    if (v.plan_blocked) return true;
    // Someone left a station (a place is free) or entered the yard (a new queue head).
    if (v.status == VehicleStatus::driving && v.status_since == s.tick - 1) return true;
  }
  // A new head of the queue has never been planned; a metered head waiting for room has.
  const VehicleState* head = outside_queue_head(vehicles);
  return head != nullptr && head->path.empty() && head->plan_hash == 0;
}

}  // namespace

TickPlan plan_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& s) {
  TickPlan result;
  result.snapshot_hash = hash(s);
  const Tick k = s.tick;
  const auto vehicles = vehicles_at_tick(yard, s);
  result.next.resize(vehicles.size());
  result.replanned = triggers_replan(s, vehicles);
  if (!result.replanned) {
    for (std::size_t i = 0; i < vehicles.size(); ++i) result.next[i] = follow_path(yard, s, vehicles[i]);
    return result;
  }

  const VehicleState* head = outside_queue_head(vehicles);
  std::vector<int> used(yard.stations().size(), 0);
  for (const auto& v : vehicles) {
    if (is_inside(v) && v.station < used.size()) ++used[v.station];
  }
  struct Entry {
    std::size_t index;
    std::int64_t priority;
    bool committed;
  };
  std::vector<Entry> order;
  std::vector<bool> planned(vehicles.size(), false);
  std::vector<bool> stale(vehicles.size(), false);
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const auto& v = vehicles[i];
    if (is_stale(s, v.vehicle)) {
      // Not planned: an obstacle wherever it may be. Whatever place it was heading for or
      // was admitted to stays counted as taken.
      stale[i] = true;
      if (is_on_road(v) && v.assignment < used.size()) ++used[v.assignment];
      continue;
    }
    if (entering_now(s, v)) {
      ++used[v.station];
      continue;
    }
    const bool needs_plan =
        is_on_road(v) || (is_inside(v) && v.task_done && v.status != VehicleStatus::failed_inspection) || &v == head;
    if (!needs_plan) continue;
    const bool committed = is_on_road(v) && v.assignment < yard.stations().size() &&
                           (v.entry_request == v.assignment || admits(s.stations[v.assignment], v.vehicle));
    if (committed) ++used[v.assignment];
    order.push_back({i, priority_micro(v, k, yard.expected_circuit_travel_ticks(), config.weights), committed});
    planned[i] = true;
  }
  std::sort(order.begin(), order.end(), [&](const Entry& a, const Entry& b) {
    return higher_priority(a.priority, vehicles[a.index].vehicle, b.priority, vehicles[b.index].vehicle);
  });

  std::vector<AssignmentRequest> requests;
  requests.reserve(order.size());
  for (const auto& e : order) {
    const auto& v = vehicles[e.index];
    AssignmentRequest r;
    r.vehicle = v.vehicle;
    r.remaining = v.remaining;
    r.failed_inspection = v.failed_inspection;
    r.previous = v.assignment;
    r.committed = e.committed;
    if (is_on_road(v)) {
      r.from_cell = yard.index(v.cell);
    } else if (is_inside(v)) {
      r.inside = v.station;
      r.from_cell = yard.index(yard.station(v.station).exit);
      r.extra_ticks = 1;
    } else {
      r.from_cell = yard.index(yard.entrance());
      r.extra_ticks = 1;
    }
    requests.push_back(r);
  }
  const auto assignments = assign_stations(yard, requests, used);
  // Gate metering keeps parking able to take every vehicle already in the yard that still
  // has tasks to do: admitting one more must leave a parking bay for each of them.
  int parking_free = 0;
  for (StationId id : yard.stations_of(StationKind::parking)) parking_free += yard.station(id).capacity - used[id];
  int open_in_yard = 0;
  for (const auto& v : vehicles) {
    const bool parked_here = is_inside(v) && yard.station(v.station).kind == StationKind::parking;
    if (v.status != VehicleStatus::waiting_outside && !parked_here && !v.failed_inspection && v.remaining != 0) {
      ++open_in_yard;
    }
  }

  PlannerScratch& work = thread_scratch(yard, config.horizon);
  ReservationTable& table = *work.table;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const auto& v = vehicles[i];
    if (!is_on_road(v)) continue;
    // Vehicles not planned yet are obstacles where they stand, so that waiting in place is
    // always a conflict-free plan for each of them.
    if (stale[i]) continue;
    if (planned[i])
      table.hold(yard.index(v.cell), k - 1, v.vehicle);
    else
      table.reserve(yard.index(v.cell), k - 1, v.vehicle);
  }
  // The stale-peer rule (docs/design.md, section 5): every cell a stale vehicle may be in is taken for good.
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    if (!stale[i]) continue;
    for (int cell : stale_cells(yard, vehicles[i])) table.hold(cell, k - 1, vehicles[i].vehicle);
  }
  // Which vehicle not planned yet stands on each cell: they are obstacles until planned.
  std::vector<int> obstacle_at(static_cast<std::size_t>(yard.cell_count()), -1);
  for (std::size_t j = 0; j < order.size(); ++j) {
    const auto& v = vehicles[order[j].index];
    if (is_on_road(v)) obstacle_at[static_cast<std::size_t>(yard.index(v.cell))] = static_cast<int>(j);
  }
  enum class Progress : std::uint8_t { waiting, planning, done };
  std::vector<Progress> progress(order.size(), Progress::waiting);

  auto plan_one = [&](std::size_t j) {
    const auto& v = vehicles[order[j].index];
    VehicleState w = v;
    w.priority_micro = order[j].priority;
    w.plan_hash = result.snapshot_hash;
    w.assignment = assignments[j].target;
    w.path.clear();
    w.plan_blocked = false;
    auto& out = result.next[order[j].index];
    const bool outside = v.status == VehicleStatus::waiting_outside;
    const bool task_station =
        w.assignment < yard.stations().size() && yard.station(w.assignment).kind != StationKind::parking;
    if (outside && config.meter_entrance && (!task_station || parking_free < open_in_yard + 1)) {
      w.assignment = kNoStation;  // waits outside: see OrchestratedConfig::meter_entrance
      out = advance_vehicle(yard, s, w, kOffRoad);
      return;
    }
    if (w.assignment == kNoStation) {
      out = w;
      out.tick = k;
      if (out.status != VehicleStatus::stranded) out.status_since = k;
      if (is_on_road(v)) out.station = kNoStation;  // in a bay it stays in its station
      out.status = VehicleStatus::stranded;
      return;
    }
    if (is_inside(v) && w.assignment == v.station) {  // stays parked: nowhere better to go
      out = advance_vehicle(yard, s, w, kOffRoad);
      return;
    }
    PathQuery q;
    q.vehicle = v.vehicle;
    q.start_tick = k - 1;
    q.target = w.assignment;
    q.horizon = config.horizon;
    q.wait_slack = config.wait_slack;
    if (is_on_road(v)) {
      q.start_cell = yard.index(v.cell);
      table.release_hold(q.start_cell);
      obstacle_at[static_cast<std::size_t>(q.start_cell)] = -1;
    } else {
      q.entry_cell = yard.index(is_inside(v) ? yard.station(v.station).exit : yard.entrance());
    }
    if (w.assignment != kToExit) {
      if (admits(s.stations[w.assignment], v.vehicle)) {
        q.earliest_inside = k;
        q.admission_certain = true;
      } else {
        q.earliest_inside = v.entry_request == w.assignment ? k + 1 : k + 2;
      }
    }
    const PathPlan plan = work.astar->plan(yard, q, table);
    SpaceTimeAStar::reserve(q, plan, table);
    result.expansions += plan.expansions;
    ++result.planned;
    Cell next = is_on_road(v) ? v.cell : kOffRoad;
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
      const Cell cell = plan.cells[c] >= 0 ? yard.cell(plan.cells[c]) : kOffRoad;
      if (c == 0)
        next = cell;
      else
        w.path.push_back(cell);
    }
    w.plan_blocked = !plan.reached;
    out = advance_vehicle(yard, s, w, next);
    update_entry_request(yard, out, k);
  };

  // Priority inheritance: a vehicle not planned yet that stands on the free-road route of
  // the one being planned is planned first, so that queues on a one-way lane are planned
  // front to back instead of the one behind treating the one ahead as a wall.
  std::vector<std::size_t> stack;
  for (std::size_t root = 0; root < order.size(); ++root) {
    if (progress[root] != Progress::waiting) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const std::size_t j = stack.back();
      if (progress[j] == Progress::done) {
        stack.pop_back();
        continue;
      }
      progress[j] = Progress::planning;
      const auto& v = vehicles[order[j].index];
      const StationId target = assignments[j].target;
      int blocker = -1;
      if (target != kNoStation && !(is_inside(v) && target == v.station)) {
        const auto& field = yard.distance_field(target);
        int at = is_on_road(v) ? yard.index(v.cell)
                               : yard.index(is_inside(v) ? yard.station(v.station).exit : yard.entrance());
        if (!is_on_road(v) && obstacle_at[static_cast<std::size_t>(at)] >= 0)
          blocker = obstacle_at[static_cast<std::size_t>(at)];
        for (int steps = 0; blocker < 0 && at >= 0 && field[static_cast<std::size_t>(at)] > 0 && steps < kUnreachable;
             ++steps) {
          int hop = -1;
          for (Direction d : kDirections) {
            const int n = yard.move(at, d);
            if (n >= 0 && field[static_cast<std::size_t>(n)] < field[static_cast<std::size_t>(at)]) {
              hop = n;
              break;
            }
          }
          at = hop;
          if (at >= 0 && obstacle_at[static_cast<std::size_t>(at)] >= 0)
            blocker = obstacle_at[static_cast<std::size_t>(at)];
        }
      }
      if (blocker >= 0 && progress[static_cast<std::size_t>(blocker)] == Progress::waiting) {
        stack.push_back(static_cast<std::size_t>(blocker));
        continue;
      }
      plan_one(j);
      progress[j] = Progress::done;
      stack.pop_back();
    }
  }
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    if (planned[i]) continue;
    VehicleState w = vehicles[i];
    w.path.clear();
    if (stale[i]) {  // its own agent decides it (VehicleAgent::decide); this is a placeholder
      w.tick = k;
      w.plan_blocked = true;
      result.next[i] = w;
      continue;
    }
    result.next[i] = advance_vehicle(yard, s, w, kOffRoad);
  }
  return result;
}

}  // namespace yard::core
