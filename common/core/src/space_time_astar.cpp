#include "yard/core/space_time_astar.hpp"

#include <algorithm>
#include <queue>
#include <stdexcept>
#include <tuple>

namespace yard::core {

ReservationTable::ReservationTable(int cell_count) : slots_(static_cast<std::size_t>(cell_count)) {}

ReservationTable::Slot& ReservationTable::touch(int cell) {
  auto& s = slots_.at(static_cast<std::size_t>(cell));
  if (!s.touched) {
    s.touched = true;
    touched_.push_back(cell);
  }
  return s;
}

void ReservationTable::clear() {
  for (int cell : touched_) slots_[static_cast<std::size_t>(cell)] = Slot{};
  touched_.clear();
}

void ReservationTable::reserve(int cell, Tick tick, VehicleId vehicle) {
  auto& s = touch(cell);
  s.reserved.emplace_back(tick, vehicle);
  s.last = std::max(s.last, tick);
}

void ReservationTable::hold(int cell, Tick from, VehicleId vehicle) {
  auto& s = touch(cell);
  s.hold_from = from;
  s.hold_vehicle = vehicle;
}

void ReservationTable::release_hold(int cell) {
  auto& s = touch(cell);
  s.hold_from = std::numeric_limits<Tick>::max();
  s.hold_vehicle = kNobody;
}

VehicleId ReservationTable::occupant(int cell, Tick tick) const {
  const auto& s = slots_[static_cast<std::size_t>(cell)];
  if (tick >= s.hold_from) return s.hold_vehicle;
  if (tick > s.last) return kNobody;
  for (const auto& [t, v] : s.reserved) {
    if (t == tick) return v;
  }
  return kNobody;
}

bool ReservationTable::free_from(int cell, Tick tick) const {
  const auto& s = slots_[static_cast<std::size_t>(cell)];
  return s.hold_from == std::numeric_limits<Tick>::max() && s.last < tick;
}

SpaceTimeAStar::SpaceTimeAStar(int cell_count, Tick max_horizon)
    : cell_count_(cell_count), max_horizon_(max_horizon), offroad_(cell_count) {
  if (max_horizon < 2 || static_cast<std::size_t>(max_horizon) >= kMaxPathLength) {
    throw std::invalid_argument("[yard::core::SpaceTimeAStar] horizon must be in [2, " +
                                std::to_string(kMaxPathLength - 1) + "], got " + std::to_string(max_horizon));
  }
  visited_.assign(static_cast<std::size_t>(cell_count + 1) * static_cast<std::size_t>(max_horizon + 1), 0);
}

PathPlan SpaceTimeAStar::plan(const Yard& yard_, const PathQuery& q, const ReservationTable& table) {
  if (yard_.cell_count() != cell_count_) {
    throw std::invalid_argument("[yard::core::SpaceTimeAStar::plan] planner made for " + std::to_string(cell_count_) +
                                " cells, yard has " + std::to_string(yard_.cell_count()));
  }
  PathPlan result;
  const auto& field = yard_.distance_field(q.target);
  const int goal = q.target == kToExit ? yard_.index(yard_.exit()) : yard_.index(yard_.station(q.target).gate);
  const int exit_cell = yard_.index(yard_.exit());
  auto h_of = [&](int node) {
    return node == offroad_ ? field[static_cast<std::size_t>(q.entry_cell)] + 1 : field[static_cast<std::size_t>(node)];
  };
  if (++generation_ == 0) {
    std::fill(visited_.begin(), visited_.end(), 0);
    generation_ = 1;
  }
  auto seen = [&](int node, int rel) -> std::uint8_t& {
    return visited_[static_cast<std::size_t>(rel) * static_cast<std::size_t>(yard_.cell_count() + 1) +
                    static_cast<std::size_t>(node)];
  };
  arena_.clear();
  using Key = std::tuple<int, int, int, int, int>;  // f, h, node, rel, arena index
  std::priority_queue<Key, std::vector<Key>, std::greater<>> open;
  const int start = q.start_cell >= 0 ? q.start_cell : offroad_;
  if (h_of(start) >= kUnreachable) return result;  // nowhere to go: stay
  // Search no further than the free-road time plus a slack for waiting: a goal later than
  // that is treated as out of reach for now, and the plan is re-made next tick.
  const Tick horizon = std::min({q.horizon, max_horizon_, static_cast<Tick>(h_of(start) + q.wait_slack)});
  arena_.push_back({start, 0, -1});
  seen(start, 0) = generation_;
  open.emplace(h_of(start), h_of(start), start, 0, 0);

  int best = -1;  // best place to hold if the goal is out of reach
  std::tuple<int, int, int> best_key{kUnreachable, 0, 0};
  int found = -1;
  Tick inside_rel = 0;
  while (!open.empty()) {
    const auto [f, h, node, rel, index] = open.top();
    open.pop();
    ++result.expansions;
    const Tick tick = q.start_tick + rel;
    if (node == goal) {
      if (q.target == kToExit) {
        found = index;
        inside_rel = rel + 1;
        break;
      }
      const Tick inside = std::max(tick + 1, q.earliest_inside);
      const Tick release = q.admission_certain ? inside - 1 : inside;
      bool gate_free = true;
      for (Tick t = tick + 1; t <= release && gate_free; ++t) gate_free = table.is_free(node, t);
      if (gate_free && inside - q.start_tick <= horizon + 1) {
        found = index;
        inside_rel = inside - q.start_tick;
        result.gate_release = release;
        break;
      }
    }
    const bool holdable = node == offroad_ ? q.start_cell < 0 && rel == 0 : table.free_from(node, tick);
    if (holdable) {
      const std::tuple<int, int, int> key{node == offroad_ ? kUnreachable - 1 : h, rel, node};
      if (key < best_key) {
        best_key = key;
        best = index;
      }
    }
    if (rel >= horizon) continue;
    const int next_rel = rel + 1;
    const Tick next_tick = tick + 1;
    // A copy: clang 14 cannot capture a structured binding.
    auto push = [&, parent = index](int next) {
      std::uint8_t& mark = seen(next, next_rel);
      if (mark == generation_) return;
      const int nh = h_of(next);
      if (nh >= kUnreachable) return;
      mark = generation_;
      arena_.push_back({next, next_rel, parent});
      open.emplace(next_rel + nh, nh, next, next_rel, static_cast<int>(arena_.size() - 1));
    };
    if (node == offroad_) {
      push(offroad_);
      if (table.is_free(q.entry_cell, next_tick)) push(q.entry_cell);
      continue;
    }
    if (table.is_free(node, next_tick)) push(node);
    for (Direction d : kDirections) {
      const int next = yard_.move(node, d);
      if (next < 0 || (next == exit_cell && q.target != kToExit)) continue;
      if (!table.is_free(next, next_tick)) continue;
      const VehicleId other = table.occupant(next, tick);
      if (other != kNobody && table.occupant(node, next_tick) == other) continue;  // swap
      push(next);
    }
  }
  // Out of reach from a bay or from outside: better to wait there than to block a road.
  if (found < 0 && q.start_cell < 0) best = 0;
  const int last = found >= 0 ? found : best;
  if (last < 0) return result;
  std::vector<int> reversed;
  for (int i = last; i >= 0; i = arena_[static_cast<std::size_t>(i)].parent) {
    reversed.push_back(arena_[static_cast<std::size_t>(i)].node);
  }
  reversed.pop_back();  // the start itself
  for (auto it = reversed.rbegin(); it != reversed.rend(); ++it) result.cells.push_back(*it == offroad_ ? -1 : *it);
  if (found >= 0) {
    result.reached = true;
    const int gate = result.cells.empty() ? start : result.cells.back();
    while (static_cast<Tick>(result.cells.size()) + 1 < inside_rel) result.cells.push_back(gate);
    result.cells.push_back(-1);
  }
  return result;
}

void SpaceTimeAStar::reserve(const PathQuery& q, const PathPlan& plan, ReservationTable& table) {
  if (q.start_cell >= 0) table.reserve(q.start_cell, q.start_tick, q.vehicle);
  int last_cell = q.start_cell;
  Tick last_tick = q.start_tick;
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    const Tick t = q.start_tick + static_cast<Tick>(i) + 1;
    if (plan.cells[i] >= 0) {
      table.reserve(plan.cells[i], t, q.vehicle);
      last_cell = plan.cells[i];
      last_tick = t;
    }
  }
  if (plan.reached) {
    if (q.target != kToExit && last_cell >= 0) {
      for (Tick t = last_tick + 1; t <= plan.gate_release; ++t) table.reserve(last_cell, t, q.vehicle);
    }
    return;
  }
  const bool ends_on_road = plan.cells.empty() ? q.start_cell >= 0 : plan.cells.back() >= 0;
  if (ends_on_road && last_cell >= 0) table.hold(last_cell, last_tick, q.vehicle);
}

void PlannerScratch::prepare(const Yard& yard, Tick horizon) {
  if (!astar || astar->cell_count() != yard.cell_count() || astar->max_horizon() != horizon) {
    table = std::make_unique<ReservationTable>(yard.cell_count());
    astar = std::make_unique<SpaceTimeAStar>(yard.cell_count(), horizon);
  }
  table->clear();
}

PlannerScratch& thread_scratch() {
  thread_local PlannerScratch scratch;
  return scratch;
}

}  // namespace yard::core
