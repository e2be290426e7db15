#include "yard/core/adaptive.hpp"

#include <algorithm>
#include <cstdint>

#include "bay_handovers.hpp"
#include "charging_order.hpp"
#include "circles_of_waits.hpp"
#include "path_query.hpp"
#include "place_ledger.hpp"
#include "yard/core/assignment.hpp"
#include "yard/core/motion.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {

namespace {

/// What the planner does with a vehicle this tick.
enum class Role : std::uint8_t {
  follow,     ///< keeps to its broadcast path (or stays where it is without one)
  stale,      ///< its own agent holds it still; everyone plans around where it may be
  road,       ///< on the road and re-planned (blocked, or everyone on the road is)
  mover,      ///< done where it is, or heading the queue outside: wants its next place
  departing,  ///< charging, its way out after the charge planned this tick (rule 7)
};

/// One tick of the adaptive plan. Members are the planner's state for that tick only.
class AdaptivePlanner {
 public:
  AdaptivePlanner(const Yard& yard, const OrchestratedConfig& config, const Snapshot& s, PlannerScratch& scratch)
      : yard_(yard),
        config_(config),
        s_(s),
        k_(s.tick),
        vehicles_(vehicles_at_tick(yard, s)),
        order_(adaptive_task_order(yard)),
        bottleneck_(order_[2]),
        before_bottleneck_(static_cast<TaskMask>(task_bit(order_[0]) | task_bit(order_[1]))),
        roles_(vehicles_.size(), Role::follow),
        claim_(vehicles_.size(), kNoStation),
        early_(vehicles_.size(), false),
        first_pick_(vehicles_.size(), false),
        earliest_inside_(vehicles_.size(), 0),
        places_(yard, bottleneck_, before_bottleneck_),
        wanted_(kStationKindCount, 0),
        priority_(vehicles_.size(), 0),
        scratch_(scratch) {
    result_.snapshot_hash = hash(s);
    result_.next.resize(vehicles_.size());
  }

  TickPlan run() {
    classify();
    const bool any_to_plan =
        std::any_of(roles_.begin(), roles_.end(), [](Role r) { return r == Role::road || r == Role::mover; });
    if (!any_to_plan) {
      for (std::size_t i = 0; i < vehicles_.size(); ++i) result_.next[i] = decide_unplanned(i);
      return std::move(result_);
    }
    result_.replanned = true;
    scratch_.prepare(yard_, config_.horizon);
    count_places();
    reserve_the_road();
    for (std::size_t i : by_priority(Role::road)) plan_on_road(i);
    const std::vector<std::size_t> movers = by_priority(Role::mover);
    claim_places(movers);
    for (std::size_t i : movers) plan_move(i);
    move_circles_of_waits(movers);
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (roles_[i] == Role::follow || roles_[i] == Role::stale) result_.next[i] = decide_unplanned(i);
    }
    return std::move(result_);
  }

 private:
  [[nodiscard]] bool wants_next_place(const VehicleState& v, const VehicleState* head) const {
    if (&v == head) return true;
    // A vehicle parked for good after a failed inspection never moves again.
    return is_inside(v) && v.task_done && v.status != VehicleStatus::failed_inspection;
  }

  void classify() {
    const VehicleState* head = outside_queue_head(vehicles_);
    bool replan_road = !s_.stale.empty();
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (is_stale(s_, v.vehicle)) {
        roles_[i] = Role::stale;
      } else if (is_on_road(v)) {
        // A path that stopped short of its goal (a gate that did not admit in time) breaks
        // the promise every committed path makes to the others: the whole road is planned
        // anew, the orchestrated way, with vehicles not planned yet as obstacles.
        if (v.plan_blocked || v.path.empty()) replan_road = true;
      } else if (wants_next_place(v, head) && v.path.empty()) {
        roles_[i] = Role::mover;
        if (auto kind = next_kind(v)) ++wanted_[static_cast<std::size_t>(*kind)];
      }
    }
    if (!replan_road) return;
    // Departures not yet on the road were planned around the old road paths: they are
    // called off and tried again after the road.
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (roles_[i] != Role::follow) continue;
      const auto& v = vehicles_[i];
      if (is_on_road(v)) {
        roles_[i] = Role::road;
      } else if (!v.path.empty()) {
        // A vehicle still at work keeps the way out committed for it (rule 7): the road is
        // planned around it, and it may not leave before its task ends.
        if (is_inside(v) && !v.task_done) continue;
        roles_[i] = Role::mover;
        if (auto kind = next_kind(v)) ++wanted_[static_cast<std::size_t>(*kind)];
      }
    }
  }

  [[nodiscard]] std::optional<StationKind> next_kind(const VehicleState& v) const {
    if (v.failed_inspection) return StationKind::parking;
    return next_task_kind(order_, v.remaining);
  }

  /// Places taken: bays occupied, and the places that vehicles on the road or leaving with a
  /// committed path are heading for. Movers choose theirs afterwards.
  void count_places() {
    const auto stations = yard_.stations().size();
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (is_inside(v) || is_on_road(v)) ++in_yard_;
      if (is_inside(v) && v.station < stations) places_.take(v.station);
      const bool heading = is_on_road(v) || (roles_[i] == Role::follow && !v.path.empty());
      if (heading && v.assignment < stations) places_.take(v.assignment);
      if (places_.holds_fallback(v, heading)) places_.keep_fallback();
    }
    cover_handovers();
  }

  /// Rule 7: the vehicles counted for a charging station beyond its bays took the bays whose
  /// charges end soonest; each of those occupants left with a path committed then. One that
  /// is done without a path (its departure was called off) chooses its place before anyone.
  void cover_handovers() {
    if (bottleneck_ != StationKind::charging) return;
    handovers_ = charging_handovers(yard_, vehicles_, k_);
    covered_.assign(yard_.stations().size(), 0);
    for (std::size_t x = 0; x < handovers_.size(); ++x) {
      const auto& handovers = handovers_[x];
      const int excess = places_.used_at(static_cast<StationId>(x)) - yard_.stations()[x].capacity;
      for (std::size_t j = 0; static_cast<int>(j) < excess && j < handovers.size(); ++j) {
        if (handovers[j].occupant_done && vehicles_[handovers[j].occupant].path.empty()) {
          first_pick_[handovers[j].occupant] = true;
        }
        ++covered_[x];
      }
    }
  }

  /// Every committed path, stale vehicle and vehicle still to be planned on the road goes
  /// into the reservation table before anyone is planned.
  void reserve_the_road() {
    auto& table = *scratch_.table;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (roles_[i] == Role::stale) {
        for (int cell : stale_cells(yard_, v)) table.hold(cell, k_ - 1, v.vehicle);
      } else if (roles_[i] == Role::road) {
        table.hold(yard_.index(v.cell), k_ - 1, v.vehicle);
      } else if (roles_[i] == Role::follow) {
        reserve_committed_path(yard_, v, k_, *scratch_.table);
      }
    }
  }

  [[nodiscard]] std::vector<std::size_t> by_priority(Role role) {
    std::vector<std::size_t> ids;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      if (roles_[i] != role) continue;
      ids.push_back(i);
      priority_[i] = priority_micro(vehicles_[i], k_, yard_.expected_circuit_travel_ticks(), config_.weights);
    }
    std::sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) {
      return higher_priority(priority_[a], vehicles_[a].vehicle, priority_[b], vehicles_[b].vehicle);
    });
    return ids;
  }

  [[nodiscard]] int start_cell_of(const VehicleState& v) const {
    if (is_on_road(v)) return yard_.index(v.cell);
    return yard_.index(is_inside(v) ? yard_.station(v.station).exit : yard_.entrance());
  }

  /// The place a mover goes next, counted for it, or kNoStation.
  StationId choose_place(const VehicleState& v) {
    const auto kind = next_kind(v);
    if (!kind) return kToExit;
    if (v.status == VehicleStatus::waiting_outside && !gate_open()) return kNoStation;
    const int from = start_cell_of(v);
    StationId place =
        *kind == StationKind::parking ? places_.parking_place(v, from) : places_.nearest_with_room(from, *kind);
    // A done vehicle whose next kind is full makes way for whoever waits for its bay.
    const bool in_task_station = is_inside(v) && yard_.station(v.station).kind != StationKind::parking;
    if (place == kNoStation && in_task_station &&
        wanted_[static_cast<std::size_t>(yard_.station(v.station).kind)] > 0) {
      place = places_.parking_place(v, from);
    }
    places_.count_claim(v, place);
    return place;
  }

  /// Decides every mover's place before any path is planned. An occupant whose bay was handed
  /// over chooses first. The bottleneck's free bays go to the vehicles that want it next, and
  /// its bays about to free to those of them still without one (rule 7); then free bays to
  /// vehicles that may take it early (with a parking fallback kept for them); everyone else
  /// chooses by priority.
  void claim_places(const std::vector<std::size_t>& movers) {
    std::vector<std::size_t> first, in_order, early, rest;
    for (std::size_t i : movers) {
      const auto& v = vehicles_[i];
      const auto kind = next_kind(v);
      if (first_pick_[i]) {
        first.push_back(i);
      } else if (kind == bottleneck_) {
        in_order.push_back(i);
      } else if (may_take_bottleneck_early(v)) {
        early.push_back(i);
      } else {
        rest.push_back(i);
      }
    }
    for (std::size_t i : first) claim_[i] = choose_place(vehicles_[i]);
    const std::vector<BayHandover> offered = bottleneck_ == StationKind::charging
                                                 ? offered_handovers(handovers_, covered_, vehicles_, k_)
                                                 : std::vector<BayHandover>{};
    serve_bottleneck_order(in_order, offered);
    for (std::size_t i : in_order) claim_[i] = choose_place(vehicles_[i]);
    claim_handovers(in_order, offered);
    serve_bottleneck_order(early, {});
    for (std::size_t i : early) {
      if (!claim_early(i)) rest.push_back(i);
    }
    // The movers that chose by priority keep the priority order among themselves.
    std::sort(rest.begin(), rest.end(), [&](std::size_t a, std::size_t b) {
      return higher_priority(priority_[a], vehicles_[a].vehicle, priority_[b], vehicles_[b].vehicle);
    });
    for (std::size_t i : rest) claim_[i] = choose_place(vehicles_[i]);
  }

  /// Rule 7: the vehicles that want charging next and found no free bay take, in their order,
  /// the bays that free next, one a station and tick. A vehicle sets off only once it would
  /// not arrive before its bay frees, and only after the occupant's way out, from the tick
  /// after its charge ends, is planned and committed, so that nothing holds the occupant in.
  void claim_handovers(const std::vector<std::size_t>& in_order, const std::vector<BayHandover>& offered) {
    std::size_t next = 0;
    for (std::size_t i : in_order) {
      if (claim_[i] != kNoStation) continue;
      if (next == offered.size()) return;
      const BayHandover& h = offered[next++];
      const auto& v = vehicles_[i];
      if (v.status == VehicleStatus::waiting_outside && !gate_open()) continue;
      const int distance = yard_.distance_to_gate(h.station, start_cell_of(v));
      if (distance >= kUnreachable || k_ + distance + 1 < h.free_at()) continue;
      const auto out_on_road = commit_departure(h);
      if (!out_on_road) continue;
      places_.take(h.station);
      claim_[i] = h.station;
      earliest_inside_[i] = *out_on_road + kRoadToInsideTicks;
    }
  }

  /// Counts a place after its charge for the occupant of `h` (its next kind's nearest with
  /// room, or the parking place kept for a vehicle that took charging early), plans its way
  /// there from the tick after the charge ends and commits it. Returns the first tick it is
  /// on the road, or nullopt (nothing counted or reserved) when there is no place or path.
  std::optional<Tick> commit_departure(const BayHandover& h) {
    const std::size_t o = h.occupant;
    const VehicleState& v = vehicles_[o];
    const int from = yard_.index(yard_.station(h.station).exit);
    const auto after = next_task_kind(order_, static_cast<TaskMask>(v.remaining & ~task_bit(StationKind::charging)));
    StationId place = kToExit;
    if (after) place = places_.nearest_with_room(from, *after);
    if (place == kNoStation && places_.holds_fallback(v, false)) place = places_.parking_place(v, from);
    if (place == kNoStation) return std::nullopt;
    const auto departure =
        plan_departure(yard_, query_for(v, place), h, k_, *scratch_.astar, *scratch_.table, result_.expansions);
    if (!departure) return std::nullopt;
    places_.count_claim(v, place);
    VehicleState w = v;
    w.assignment = place;
    priority_[o] = priority_micro(v, k_, yard_.expected_circuit_travel_ticks(), config_.weights);
    result_.next[o] = take_plan(o, w, departure->from_now);
    roles_[o] = Role::departing;
    return departure->on_road;
  }

  [[nodiscard]] bool may_take_bottleneck_early(const VehicleState& v) const {
    return !v.failed_inspection && (v.remaining & task_bit(bottleneck_)) != 0 &&
           (v.remaining & before_bottleneck_) != 0;
  }

  /// A bottleneck bay for mover i ahead of its order, with a parking place kept for it.
  bool claim_early(std::size_t i) {
    const auto& v = vehicles_[i];
    if (v.status == VehicleStatus::waiting_outside && !gate_open()) return false;
    if (!places_.may_add_holder()) return false;
    const StationId place = places_.nearest_with_room(start_cell_of(v), bottleneck_);
    if (place == kNoStation) return false;
    places_.take_early(place);
    claim_[i] = place;
    early_[i] = true;
    return true;
  }

  /// The order in which vehicles get the bottleneck's bays: charging's by rule 4
  /// (charging_order.hpp), the others by priority.
  void serve_bottleneck_order(std::vector<std::size_t>& ids, const std::vector<BayHandover>& offered) const {
    if (bottleneck_ != StationKind::charging || ids.empty()) return;
    std::vector<StationId> handing_over_at;
    for (const BayHandover& h : offered) handing_over_at.push_back(h.station);
    // Where everyone is only matters once the window is over (charging_order.hpp).
    const std::vector<StationId> place = k_ > config_.peak_end ? places_now() : std::vector<StationId>{};
    ids = charging_order(yard_, {k_, config_.peak_end, order_}, vehicles_, place, std::move(ids), handing_over_at);
  }

  /// The station each vehicle is in, heads for or has been counted for this tick.
  [[nodiscard]] std::vector<StationId> places_now() const {
    std::vector<StationId> place(vehicles_.size(), kNoStation);
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
      const auto& v = vehicles_[i];
      if (is_inside(v)) {
        place[i] = v.station;
      } else if (is_on_road(v) || (roles_[i] == Role::follow && !v.path.empty())) {
        place[i] = v.assignment;
      } else {
        place[i] = claim_[i];
      }
    }
    return place;
  }

  /// The policy file's admission limits, for the head of the queue outside (at most one
  /// vehicle a tick enters, so counts taken before it stay right).
  [[nodiscard]] bool gate_open() const {
    const AdmissionLimits& limits = config_.admission;
    if (limits.max_in_yard > 0 && in_yard_ >= limits.max_in_yard) return false;
    if (limits.parking_reserve == 0) return true;
    const std::uint32_t free = places_.free_parking();
    return free >= places_.fallbacks() && free - places_.fallbacks() >= limits.parking_reserve;
  }

  [[nodiscard]] PathQuery query_for(const VehicleState& v, StationId target) const {
    return path_query(yard_, s_, config_, v, target);
  }

  /// Sets `w`'s path from `plan` and moves it to its first cell.
  VehicleState take_plan(std::size_t i, VehicleState w, const PathPlan& plan) {
    w.priority_micro = priority_[i];
    w.plan_hash = result_.snapshot_hash;
    ++result_.planned;
    return take_planned_path(yard_, s_, vehicles_[i], std::move(w), plan);
  }

  /// A vehicle on the road planned anew. Its place stays counted for it; one that has none
  /// (possible only after a stale peer's silence) waits where it is until one frees up.
  void plan_on_road(std::size_t i) {
    const auto& v = vehicles_[i];
    auto& table = *scratch_.table;
    const int cell = yard_.index(v.cell);
    table.release_hold(cell);
    VehicleState w = v;
    if (w.assignment == kNoStation) {
      w.assignment = choose_place(v);
      if (w.assignment == kNoStation) {
        table.hold(cell, k_ - 1, v.vehicle);
        w.path.clear();
        w.plan_blocked = true;
        result_.next[i] = advance_vehicle(yard_, s_, w, v.cell);
        return;
      }
    }
    const PathQuery q = query_for(v, w.assignment);
    const PathPlan plan = scratch_.astar->plan(yard_, q, table);
    result_.expansions += plan.expansions;
    SpaceTimeAStar::reserve(q, plan, table);
    result_.next[i] = take_plan(i, w, plan);
  }

  /// A vehicle that wants its next place leaves only with the place counted for it and a
  /// path that reaches it; otherwise it stays where it is.
  void plan_move(std::size_t i) {
    const auto& v = vehicles_[i];
    VehicleState w = v;
    w.path.clear();
    w.plan_blocked = false;
    w.assignment = claim_[i];
    if (w.assignment != kNoStation) {
      PathQuery q = query_for(v, w.assignment);
      if (earliest_inside_[i] > q.earliest_inside) {
        q.earliest_inside = earliest_inside_[i];
        q.admission_certain = false;
      }
      const PathPlan plan = scratch_.astar->plan(yard_, q, *scratch_.table);
      result_.expansions += plan.expansions;
      if (plan.reached) {
        SpaceTimeAStar::reserve(q, plan, *scratch_.table);
        result_.next[i] = take_plan(i, w, plan);
        return;
      }
      places_.release_claim(vehicles_[i], early_[i], w.assignment);
    }
    w.assignment = kNoStation;
    result_.next[i] = advance_vehicle(yard_, s_, w, kOffRoad);
  }

  /// Rule 6: vehicles that found no place and wait where they are, each for the kind of the
  /// next one's place, move at once, each into the place the next one leaves
  /// (circles_of_waits.hpp); places stay counted as they were.
  void move_circles_of_waits(const std::vector<std::size_t>& movers) {
    std::vector<std::size_t> ids;
    std::vector<WaitingVehicle> waiting;
    for (std::size_t i : movers) {
      const auto& v = vehicles_[i];
      if (claim_[i] != kNoStation || !is_inside(v) || v.station >= yard_.stations().size()) continue;
      if (const auto kind = next_kind(v)) {
        ids.push_back(i);
        waiting.push_back({yard_.station(v.station).kind, *kind});
      }
    }
    for_each_circle_of_waits(waiting, [&](const std::vector<std::size_t>& circle) {
      std::vector<std::size_t> members;
      std::vector<PathQuery> queries;
      for (std::size_t at = 0; at < circle.size(); ++at) {
        members.push_back(ids[circle[at]]);
        queries.push_back(query_for(vehicles_[members.back()], next_place(ids, circle, at)));
      }
      const auto plans = plan_circle(yard_, queries, *scratch_.astar, *scratch_.table, result_.expansions);
      if (!plans) return false;
      for (std::size_t at = 0; at < circle.size(); ++at) {
        VehicleState w = vehicles_[members[at]];
        w.path.clear();
        w.plan_blocked = false;
        w.assignment = next_place(ids, circle, at);
        result_.next[members[at]] = take_plan(members[at], w, (*plans)[at]);
      }
      return true;
    });
  }

  /// The place of the vehicle after the one at `at` of `circle` (the first after the last).
  [[nodiscard]] StationId next_place(const std::vector<std::size_t>& ids, const std::vector<std::size_t>& circle,
                                     std::size_t at) const {
    return vehicles_[ids[circle[(at + 1) % circle.size()]]].station;
  }

  VehicleState decide_unplanned(std::size_t i) const {
    const auto& v = vehicles_[i];
    if (roles_[i] != Role::stale) return follow_path(yard_, s_, v);
    VehicleState w = v;  // its own agent decides it (VehicleAgent::decide); a placeholder
    w.path.clear();
    w.tick = k_;
    w.plan_blocked = true;
    return w;
  }

  const Yard& yard_;
  const OrchestratedConfig& config_;
  const Snapshot& s_;
  const Tick k_;
  const std::vector<VehicleState> vehicles_;
  const std::array<StationKind, 4> order_;
  const StationKind bottleneck_;      ///< the tightest kind before loading (order_[2])
  const TaskMask before_bottleneck_;  ///< the kinds the order puts before it
  std::vector<Role> roles_;
  std::vector<StationId> claim_;                     ///< the place counted for each mover, or kNoStation
  std::vector<bool> early_;                          ///< movers that claimed the bottleneck ahead of their order
  std::vector<bool> first_pick_;                     ///< done occupants of a bay that a handover took (rule 7)
  std::vector<Tick> earliest_inside_;                ///< a handed-over bay's first tick inside, by mover (0: none)
  std::vector<std::vector<BayHandover>> handovers_;  ///< charging bays by the tick they free
  std::vector<std::size_t> covered_;                 ///< handovers taken, by station (the first ones of each)
  PlaceLedger places_;                               ///< places taken or counted, kept fallbacks
  std::vector<int> wanted_;                          ///< movers wanting each kind next, by kind
  std::vector<std::int64_t> priority_;               ///< equation (1) of the vehicles planned, by index
  std::uint32_t in_yard_ = 0;                        ///< vehicles on the road or in a station
  PlannerScratch& scratch_;
  TickPlan result_;
};

}  // namespace

TickPlan plan_adaptive_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot,
                            PlannerScratch& scratch) {
  return AdaptivePlanner(yard, config, snapshot, scratch).run();
}

TickPlan plan_adaptive_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot) {
  return plan_adaptive_tick(yard, config, snapshot, thread_scratch());
}

}  // namespace yard::core
