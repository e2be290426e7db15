#include "yard/core/orchestrated.hpp"

#include <algorithm>

#include "path_query.hpp"

#include "yard/core/assignment.hpp"
#include "yard/core/hash.hpp"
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

/// One tick of the orchestrated plan, phase by phase (run). Members are the planner's state
/// for that tick only.
class OrchestratedPlanner {
 public:
  OrchestratedPlanner(const Yard& yard, const OrchestratedConfig& config, const Snapshot& s, PlannerScratch& scratch)
      : yard_(yard),
        config_(config),
        s_(s),
        k_(s.tick),
        vehicles_(vehicles_at_tick(yard, s)),
        head_(outside_queue_head(vehicles_)),
        used_(yard.stations().size(), 0),
        planned_(vehicles_.size(), false),
        stale_(vehicles_.size(), false),
        scratch_(scratch) {
    result_.snapshot_hash = hash(s);
    result_.next.resize(vehicles_.size());
  }

  TickPlan run() {
    result_.replanned = triggers_replan(s_, vehicles_);
    if (!result_.replanned) {
      for (std::size_t i = 0; i < vehicles_.size(); ++i) result_.next[i] = follow_path(yard_, s_, vehicles_[i]);
      return std::move(result_);
    }
    order_by_priority();
    assignments_ = config_.model == Model::paper ? assign_stations_literally(yard_, requests(), used_)
                                                 : assign_stations(yard_, requests(), used_);
    count_gate_room();
    scratch_.prepare(yard_, config_.horizon);
    reserve_the_road();
    plan_with_inheritance();
    finish();
    return std::move(result_);
  }

 private:
  struct Entry {
    std::size_t index;
    std::int64_t priority;
    bool committed;  ///< on the road to a place already counted for it
  };

  /// Counts the places taken and lists the vehicles to plan, highest priority first.
  void order_by_priority() {
    for (const auto& v : vehicles_) {
      if (is_inside(v) && v.station < used_.size()) ++used_[v.station];
    }
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (is_stale(s_, v.vehicle)) {
        // Not planned: an obstacle wherever it may be. Whatever place it was heading for or
        // was admitted to stays counted as taken.
        stale_[i] = true;
        if (is_on_road(v) && v.assignment < used_.size()) ++used_[v.assignment];
        continue;
      }
      if (entering_now(s_, v)) {
        ++used_[v.station];
        continue;
      }
      const bool needs_plan =
          is_on_road(v) || (is_inside(v) && v.task_done && v.status != VehicleStatus::failed_inspection) || &v == head_;
      if (!needs_plan) continue;
      const bool committed = is_on_road(v) && v.assignment < yard_.stations().size() &&
                             (v.entry_request == v.assignment || admits(s_.stations[v.assignment], v.vehicle));
      if (committed) ++used_[v.assignment];
      order_.push_back({i, priority_micro(v, k_, yard_.expected_circuit_travel_ticks(), config_.weights), committed});
      planned_[i] = true;
    }
    std::sort(order_.begin(), order_.end(), [&](const Entry& a, const Entry& b) {
      return higher_priority(a.priority, vehicles_[a.index].vehicle, b.priority, vehicles_[b.index].vehicle);
    });
  }

  /// The assignment requests of the vehicles to plan, in priority order.
  [[nodiscard]] std::vector<AssignmentRequest> requests() const {
    std::vector<AssignmentRequest> out;
    out.reserve(order_.size());
    for (const auto& e : order_) {
      const auto& v = vehicles_[e.index];
      AssignmentRequest r;
      r.vehicle = v.vehicle;
      r.remaining = v.remaining;
      r.failed_inspection = v.failed_inspection;
      r.previous = v.assignment;
      r.committed = e.committed;
      if (is_on_road(v)) {
        r.from_cell = yard_.index(v.cell);
      } else if (is_inside(v)) {
        r.inside = v.station;
        r.from_cell = yard_.index(yard_.station(v.station).exit);
        r.extra_ticks = 1;
      } else {
        r.from_cell = yard_.index(yard_.entrance());
        r.extra_ticks = 1;
      }
      out.push_back(r);
    }
    return out;
  }

  /// Gate metering keeps parking able to take every vehicle already in the yard that still
  /// has tasks to do: admitting one more must leave a parking bay for each of them.
  void count_gate_room() {
    for (StationId id : yard_.stations_of(StationKind::parking)) {
      parking_free_ += yard_.station(id).capacity - used_[id];
    }
    for (const auto& v : vehicles_) {
      const bool parked_here = is_inside(v) && yard_.station(v.station).kind == StationKind::parking;
      if (v.status != VehicleStatus::waiting_outside && !parked_here && !v.failed_inspection && v.remaining != 0) {
        ++open_in_yard_;
      }
    }
  }

  /// Vehicles not planned yet are obstacles where they stand, so that waiting in place is
  /// always a conflict-free plan for each of them; every cell a stale vehicle may be in is
  /// taken for good (the stale-peer rule, docs/design.md, section 5).
  void reserve_the_road() {
    ReservationTable& table = *scratch_.table;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (!is_on_road(v) || stale_[i]) continue;
      if (planned_[i])
        table.hold(yard_.index(v.cell), k_ - 1, v.vehicle);
      else
        table.reserve(yard_.index(v.cell), k_ - 1, v.vehicle);
    }
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (!stale_[i]) continue;
      for (int cell : stale_cells(yard_, vehicles_[i])) table.hold(cell, k_ - 1, vehicles_[i].vehicle);
    }
    obstacle_at_.assign(static_cast<std::size_t>(yard_.cell_count()), -1);
    for (std::size_t j = 0; j < order_.size(); ++j) {
      const auto& v = vehicles_[order_[j].index];
      if (is_on_road(v)) obstacle_at_[static_cast<std::size_t>(yard_.index(v.cell))] = static_cast<int>(j);
    }
  }

  /// The path query of ordered vehicle `j` towards `target`; frees the cell it stands on.
  PathQuery query_for(std::size_t j, StationId target) {
    const auto& v = vehicles_[order_[j].index];
    const PathQuery q = path_query(yard_, s_, config_, v, target);
    if (is_on_road(v)) {
      scratch_.table->release_hold(q.start_cell);
      obstacle_at_[static_cast<std::size_t>(q.start_cell)] = -1;
    }
    return q;
  }

  /// Decides ordered vehicle `j`: metered at the gate, stranded, staying parked, or on a
  /// new prioritized Space-Time A* path to its assignment.
  void plan_one(std::size_t j) {
    const auto& v = vehicles_[order_[j].index];
    VehicleState w = v;
    w.priority_micro = order_[j].priority;
    w.plan_hash = result_.snapshot_hash;
    w.assignment = assignments_[j].target;
    w.path.clear();
    w.plan_blocked = false;
    auto& out = result_.next[order_[j].index];
    const bool outside = v.status == VehicleStatus::waiting_outside;
    const bool task_station =
        w.assignment < yard_.stations().size() && yard_.station(w.assignment).kind != StationKind::parking;
    if (outside && config_.meter_entrance && (!task_station || parking_free_ < open_in_yard_ + 1)) {
      w.assignment = kNoStation;  // waits outside: see OrchestratedConfig::meter_entrance
      out = advance_vehicle(yard_, s_, w, kOffRoad);
      return;
    }
    if (w.assignment == kNoStation) {
      out = w;
      out.tick = k_;
      if (out.status != VehicleStatus::stranded) out.status_since = k_;
      if (is_on_road(v)) out.station = kNoStation;  // in a bay it stays in its station
      out.status = VehicleStatus::stranded;
      return;
    }
    if (is_inside(v) && w.assignment == v.station) {  // stays parked: nowhere better to go
      out = advance_vehicle(yard_, s_, w, kOffRoad);
      return;
    }
    const PathQuery q = query_for(j, w.assignment);
    const PathPlan plan = scratch_.astar->plan(yard_, q, *scratch_.table);
    SpaceTimeAStar::reserve(q, plan, *scratch_.table);
    result_.expansions += plan.expansions;
    ++result_.planned;
    out = take_planned_path(yard_, s_, v, std::move(w), plan);
  }

  /// The ordered vehicle not planned yet that stands first on the free-road route of
  /// ordered vehicle `j` to its assignment; -1 when none does.
  [[nodiscard]] int blocker_of(std::size_t j) const {
    const auto& v = vehicles_[order_[j].index];
    const StationId target = assignments_[j].target;
    if (target == kNoStation || (is_inside(v) && target == v.station)) return -1;
    const auto& field = yard_.distance_field(target);
    int at = is_on_road(v) ? yard_.index(v.cell)
                           : yard_.index(is_inside(v) ? yard_.station(v.station).exit : yard_.entrance());
    int blocker = is_on_road(v) ? -1 : obstacle_at_[static_cast<std::size_t>(at)];
    for (int steps = 0; blocker < 0 && at >= 0 && field[static_cast<std::size_t>(at)] > 0 && steps < kUnreachable;
         ++steps) {
      int hop = -1;
      for (Direction d : kDirections) {
        const int n = yard_.move(at, d);
        if (n >= 0 && field[static_cast<std::size_t>(n)] < field[static_cast<std::size_t>(at)]) {
          hop = n;
          break;
        }
      }
      at = hop;
      if (at >= 0) blocker = obstacle_at_[static_cast<std::size_t>(at)];
    }
    return blocker;
  }

  /// Priority inheritance: a vehicle not planned yet that stands on the free-road route of
  /// the one being planned is planned first, so that queues on a one-way lane are planned
  /// front to back instead of the one behind treating the one ahead as a wall.
  void plan_with_inheritance() {
    enum class Progress : std::uint8_t { waiting, planning, done };
    std::vector<Progress> progress(order_.size(), Progress::waiting);
    std::vector<std::size_t> stack;
    for (std::size_t root : planning_roots()) {
      if (progress[root] != Progress::waiting) continue;
      stack.push_back(root);
      while (!stack.empty()) {
        const std::size_t j = stack.back();
        if (progress[j] == Progress::done) {
          stack.pop_back();
          continue;
        }
        progress[j] = Progress::planning;
        const int blocker = blocker_of(j);
        if (blocker >= 0 && progress[static_cast<std::size_t>(blocker)] == Progress::waiting) {
          stack.push_back(static_cast<std::size_t>(blocker));
          continue;
        }
        plan_one(j);
        progress[j] = Progress::done;
        stack.pop_back();
      }
    }
  }

  /// Positions in order_ in the order their paths are reserved: priority order, with the
  /// arrivals (on the entrance cell, or heading the queue outside) first under Model::paper.
  [[nodiscard]] std::vector<std::size_t> planning_roots() const {
    std::vector<std::size_t> roots(order_.size());
    for (std::size_t j = 0; j < roots.size(); ++j) roots[j] = j;
    if (config_.model != Model::paper) return roots;
    const Cell entrance = yard_.entrance();
    std::stable_partition(roots.begin(), roots.end(), [&](std::size_t j) {
      const auto& v = vehicles_[order_[j].index];
      return &v == head_ || (is_on_road(v) && v.cell == entrance);
    });
    return roots;
  }

  /// Every vehicle not planned: it stays where it is, its own agent deciding a stale one.
  void finish() {
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (planned_[i]) continue;
      VehicleState w = vehicles_[i];
      w.path.clear();
      if (stale_[i]) {  // its own agent decides it (VehicleAgent::decide); this is a placeholder
        w.tick = k_;
        w.plan_blocked = true;
        result_.next[i] = w;
        continue;
      }
      result_.next[i] = advance_vehicle(yard_, s_, w, kOffRoad);
    }
  }

  const Yard& yard_;
  const OrchestratedConfig& config_;
  const Snapshot& s_;
  const Tick k_;
  const std::vector<VehicleState> vehicles_;
  const VehicleState* const head_;       ///< the head of the outside queue, or null
  std::vector<int> used_;                ///< places taken or counted, by station
  std::vector<bool> planned_;            ///< by vehicle index: in order_
  std::vector<bool> stale_;              ///< by vehicle index: its agent is silent
  std::vector<Entry> order_;             ///< the vehicles to plan, highest priority first
  std::vector<Assignment> assignments_;  ///< by position in order_
  std::vector<int> obstacle_at_;         ///< by cell: the position in order_ of the unplanned vehicle there, or -1
  int parking_free_ = 0;                 ///< parking bays not taken or counted
  int open_in_yard_ = 0;                 ///< vehicles in the yard with tasks left, not parked
  PlannerScratch& scratch_;
  TickPlan result_;
};

}  // namespace

std::uint64_t parameters_hash(const OrchestratedConfig& config) {
  Fnv1a h;
  h.value(config.weights.battery);
  h.value(config.weights.completed);
  h.value(config.weights.overtime);
  h.value(config.weights.trust);
  h.value(config.horizon);
  h.value(config.wait_slack);
  if (config.admission != AdmissionLimits{}) {
    h.value(config.admission.max_in_yard);
    h.value(config.admission.parking_reserve);
  }
  return h.digest();
}

TickPlan plan_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot,
                   PlannerScratch& scratch) {
  return OrchestratedPlanner(yard, config, snapshot, scratch).run();
}

TickPlan plan_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot) {
  return plan_tick(yard, config, snapshot, thread_scratch());
}

}  // namespace yard::core
