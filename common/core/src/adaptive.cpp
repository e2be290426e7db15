#include "yard/core/adaptive.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>

#include "yard/core/assignment.hpp"
#include "yard/core/bay_schedule.hpp"
#include "yard/core/motion.hpp"
#include "yard/core/space_time_astar.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {

std::array<StationKind, 4> adaptive_task_order(const Yard& yard) {
  std::array<StationKind, 3> first{StationKind::charging, StationKind::inspection, StationKind::cleaning};
  // The loosest kinds come first: the vehicles waiting for the tightest one then wait in the
  // bays before it and in parking, close to it, and after it only loading is left, so the
  // yard empties soon after its last bottleneck task. Rates are compared by cross-multiplied
  // integers, so that no rounding can order two kinds differently on two machines.
  auto looser = [&](StationKind a, StationKind b) {
    const auto minutes = [](StationKind k) { return static_cast<long>(mean_service_minutes(k)); };
    const long rate_a = yard.capacity_of(a) * minutes(b);
    const long rate_b = yard.capacity_of(b) * minutes(a);
    return rate_a > rate_b || (rate_a == rate_b && a < b);
  };
  std::sort(first.begin(), first.end(), looser);
  return {first[0], first[1], first[2], StationKind::loading};
}

std::optional<StationKind> next_task_kind(const std::array<StationKind, 4>& order, TaskMask remaining) {
  for (StationKind kind : order) {
    if ((remaining & task_bit(kind)) != 0) return kind;
  }
  return std::nullopt;
}

namespace {

/// What the planner does with a vehicle this tick.
enum class Role : std::uint8_t {
  follow,  ///< keeps to its broadcast path (or stays where it is without one)
  stale,   ///< its own agent holds it still; everyone plans around where it may be
  road,    ///< on the road and re-planned (blocked, or everyone on the road is)
  mover,   ///< done where it is, or heading the queue outside: wants its next place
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
        used_(yard.stations().size(), 0),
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
      if (is_inside(v) && v.station < stations) ++used_[v.station];
      const bool heading = is_on_road(v) || (roles_[i] == Role::follow && !v.path.empty());
      if (heading && v.assignment < stations) ++used_[v.assignment];
      if (holds_fallback(v, heading)) ++fallbacks_;
    }
  }

  /// A vehicle in (or heading for) a bottleneck bay with an earlier kind still to do took the
  /// bottleneck early: a parking place stays kept for it until it is out of that bay, so
  /// that it never waits there for an earlier kind.
  [[nodiscard]] bool holds_fallback(const VehicleState& v, bool heading) const {
    if ((v.remaining & before_bottleneck_) == 0) return false;
    StationId at = kNoStation;
    if (is_inside(v)) at = v.station;
    if (heading) at = v.assignment;
    return at < yard_.stations().size() && yard_.station(at).kind == bottleneck_;
  }

  /// Parking bays neither occupied nor counted for anyone (kept fallbacks not subtracted).
  [[nodiscard]] std::uint32_t free_parking() const {
    std::uint32_t free = 0;
    for (std::size_t i = 0; i < used_.size(); ++i) {
      const Station& station = yard_.stations()[i];
      if (station.kind == StationKind::parking && station.capacity > used_[i]) {
        free += static_cast<std::uint32_t>(station.capacity - used_[i]);
      }
    }
    return free;
  }

  /// The nearest parking place for `v`, or kNoStation. Kept places are left to their
  /// holders and to vehicles that failed inspection: those need parking for good, and one
  /// that waited for it would hold an inspection bay that holders may be waiting for.
  StationId parking_place(const VehicleState& v, int from) {
    const bool may_take_kept = holds_fallback(v, false) || v.failed_inspection;
    if (free_parking() <= (may_take_kept ? 0U : fallbacks_)) return kNoStation;
    return nearest_station_with_room(yard_, from, {StationKind::parking}, used_);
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
        reserve_committed(v);
      }
    }
  }

  /// Reserves the rest of a committed path: every road cell at its tick, the last road cell
  /// one tick more when the path leaves the road there (a gate or the exit), and a hold at the
  /// end of a path that ends on the road.
  void reserve_committed(const VehicleState& v) {
    auto& table = *scratch_.table;
    int last = is_on_road(v) ? yard_.index(v.cell) : -1;
    if (last >= 0) table.reserve(last, k_ - 1, v.vehicle);
    Tick t = k_;
    for (const Cell& c : v.path) {
      if (c.on_grid()) {
        last = yard_.index(c);
        table.reserve(last, t, v.vehicle);
      } else if (last >= 0) {
        table.reserve(last, t, v.vehicle);
        return;
      }
      ++t;
    }
    if (last >= 0) table.hold(last, t - 1, v.vehicle);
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
        *kind == StationKind::parking ? parking_place(v, from) : nearest_station_with_room(yard_, from, {*kind}, used_);
    // A done vehicle whose next kind is full makes way for whoever waits for its bay.
    const bool in_task_station = is_inside(v) && yard_.station(v.station).kind != StationKind::parking;
    if (place == kNoStation && in_task_station &&
        wanted_[static_cast<std::size_t>(yard_.station(v.station).kind)] > 0) {
      place = parking_place(v, from);
    }
    count_claim(v, place);
    return place;
  }

  /// Counts `place` for `v`; a holder of a fallback that takes a parking place uses it up.
  void count_claim(const VehicleState& v, StationId place) {
    if (place >= used_.size()) return;
    ++used_[place];
    if (yard_.station(place).kind == StationKind::parking && holds_fallback(v, false)) --fallbacks_;
  }

  /// Gives back what count_claim (or an early bottleneck claim) counted.
  void release_claim(std::size_t i, StationId place) {
    if (place >= used_.size()) return;
    --used_[place];
    if (early_[i]) {
      --fallbacks_;
    } else if (yard_.station(place).kind == StationKind::parking && holds_fallback(vehicles_[i], false)) {
      ++fallbacks_;
    }
  }

  /// Decides every mover's place before any path is planned. The bottleneck's free bays go
  /// first to the vehicles that want it next, then to vehicles that may take it early (with a
  /// parking fallback kept for them); everyone else chooses by priority.
  void claim_places(const std::vector<std::size_t>& movers) {
    std::vector<std::size_t> in_order, early, rest;
    for (std::size_t i : movers) {
      const auto& v = vehicles_[i];
      const auto kind = next_kind(v);
      if (kind == bottleneck_) {
        in_order.push_back(i);
      } else if (may_take_bottleneck_early(v)) {
        early.push_back(i);
      } else {
        rest.push_back(i);
      }
    }
    serve_bottleneck_order(in_order);
    for (std::size_t i : in_order) claim_[i] = choose_place(vehicles_[i]);
    serve_bottleneck_order(early);
    for (std::size_t i : early) {
      if (!claim_early(i)) rest.push_back(i);
    }
    // The movers that chose by priority keep the priority order among themselves.
    std::sort(rest.begin(), rest.end(), [&](std::size_t a, std::size_t b) {
      return higher_priority(priority_[a], vehicles_[a].vehicle, priority_[b], vehicles_[b].vehicle);
    });
    for (std::size_t i : rest) claim_[i] = choose_place(vehicles_[i]);
  }

  [[nodiscard]] bool may_take_bottleneck_early(const VehicleState& v) const {
    return !v.failed_inspection && (v.remaining & task_bit(bottleneck_)) != 0 &&
           (v.remaining & before_bottleneck_) != 0;
  }

  /// A bottleneck bay for mover i ahead of its order, with a parking place kept for it.
  bool claim_early(std::size_t i) {
    const auto& v = vehicles_[i];
    if (v.status == VehicleStatus::waiting_outside && !gate_open()) return false;
    if (free_parking() <= fallbacks_) return false;
    const StationId place = nearest_station_with_room(yard_, start_cell_of(v), {bottleneck_}, used_);
    if (place == kNoStation) return false;
    ++used_[place];
    ++fallbacks_;
    claim_[i] = place;
    early_[i] = true;
    return true;
  }

  /// The order in which vehicles get the bottleneck's bays. Only charging's task time is
  /// known ahead (the charge a vehicle needs); there the vehicles that can still leave before
  /// the arrival window ends go first, shortest charge first, so that the most vans leave in
  /// the peak, and then the rest longest charge first, so that the last charges end
  /// together and the yard empties soonest. Other bottlenecks keep the priority order.
  void serve_bottleneck_order(std::vector<std::size_t>& ids) const {
    if (bottleneck_ != StationKind::charging) return;
    std::vector<std::pair<int, Tick>> key(vehicles_.size());
    for (std::size_t i : ids) {
      const auto& v = vehicles_[i];
      Tick after = 0;
      for (StationKind kind : order_) {
        if (kind != bottleneck_ && (v.remaining & task_bit(kind)) != 0) after += mean_task_ticks(kind);
      }
      const bool leaves_in_peak = k_ + v.charge_remaining + after <= config_.peak_end;
      key[i] = {leaves_in_peak ? 0 : 1, leaves_in_peak ? v.charge_remaining : -v.charge_remaining};
    }
    std::stable_sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    if (k_ > config_.peak_end && !ids.empty()) ids = finish_soonest(ids);
  }

  /// After the arrival window every charge still to come is known (the queue outside
  /// included): the free bays go to the charges that let all of them end soonest.
  [[nodiscard]] std::vector<std::size_t> finish_soonest(const std::vector<std::size_t>& ids) const {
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
    const BaySchedule schedule = charging_schedule(yard_, k_, vehicles_, place, ids);
    std::vector<Tick> needs;
    for (std::size_t i : ids) needs.push_back(vehicles_[i].charge_remaining);
    std::vector<std::size_t> ordered;
    for (std::size_t at : finish_soonest_order(schedule, needs)) ordered.push_back(ids[at]);
    return ordered;
  }

  [[nodiscard]] static Tick mean_task_ticks(StationKind kind) {
    return ticks_from_seconds(mean_service_minutes(kind) * 60.0);
  }

  /// The policy file's admission limits, for the head of the queue outside (at most one
  /// vehicle a tick enters, so counts taken before it stay right).
  [[nodiscard]] bool gate_open() const {
    const AdmissionLimits& limits = config_.admission;
    if (limits.max_in_yard > 0 && in_yard_ >= limits.max_in_yard) return false;
    if (limits.parking_reserve == 0) return true;
    const std::uint32_t free = free_parking();
    return free >= fallbacks_ && free - fallbacks_ >= limits.parking_reserve;
  }

  [[nodiscard]] PathQuery query_for(const VehicleState& v, StationId target) const {
    PathQuery q;
    q.vehicle = v.vehicle;
    q.start_tick = k_ - 1;
    q.target = target;
    q.horizon = config_.horizon;
    q.wait_slack = config_.wait_slack;
    if (is_on_road(v))
      q.start_cell = yard_.index(v.cell);
    else
      q.entry_cell = start_cell_of(v);
    if (target != kToExit) {
      if (admits(s_.stations[target], v.vehicle)) {
        q.earliest_inside = k_;
        q.admission_certain = true;
      } else {
        q.earliest_inside = v.entry_request == target ? k_ + 1 : k_ + 2;
      }
    }
    return q;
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
      const PathQuery q = query_for(v, w.assignment);
      const PathPlan plan = scratch_.astar->plan(yard_, q, *scratch_.table);
      result_.expansions += plan.expansions;
      if (plan.reached) {
        SpaceTimeAStar::reserve(q, plan, *scratch_.table);
        result_.next[i] = take_plan(i, w, plan);
        return;
      }
      release_claim(i, w.assignment);
    }
    w.assignment = kNoStation;
    result_.next[i] = advance_vehicle(yard_, s_, w, kOffRoad);
  }

  /// Vehicles that wait in their places can wait on each other in a circle, each for the kind
  /// of the next one's place: the one wait against the task order is that of a vehicle that
  /// failed inspection, which needs parking for good while parking holds vehicles waiting for
  /// inspection or a kind before it. Such a circle moves at once, each vehicle into the place
  /// the next one leaves, when every one of them has a path that leaves its place before its
  /// follower arrives there; otherwise all of them stay.
  void move_circles_of_waits(const std::vector<std::size_t>& movers) {
    std::vector<std::size_t> waiting;
    for (std::size_t i : movers) {
      const auto& v = vehicles_[i];
      if (claim_[i] == kNoStation && is_inside(v) && v.station < yard_.stations().size() && next_kind(v)) {
        waiting.push_back(i);
      }
    }
    if (!kinds_wait_in_circle(waiting)) return;
    std::vector<bool> moved(vehicles_.size(), false);
    for (std::size_t start : waiting) {
      if (moved[start]) continue;
      const std::vector<std::size_t> circle = circle_of_waits(start, waiting, moved);
      if (circle.empty() || !move_circle(circle)) continue;
      for (std::size_t i : circle) moved[i] = true;
    }
  }

  [[nodiscard]] StationKind kind_of_place(std::size_t i) const { return yard_.station(vehicles_[i].station).kind; }

  /// Whether the kinds of the places held and the kinds waited for close a circle: a quick
  /// test over five kinds, so that the search among vehicles runs only when it can succeed.
  [[nodiscard]] bool kinds_wait_in_circle(const std::vector<std::size_t>& waiting) const {
    constexpr auto kinds = static_cast<std::size_t>(kStationKindCount);
    std::array<std::uint8_t, kinds> waits_for{};  // bit per kind waited for, by kind held
    for (std::size_t i : waiting) {
      waits_for[static_cast<std::size_t>(kind_of_place(i))] |=
          static_cast<std::uint8_t>(1U << static_cast<unsigned>(*next_kind(vehicles_[i])));
    }
    for (std::size_t from = 0; from < kinds; ++from) {
      std::uint8_t reached = waits_for[from];
      for (std::size_t step = 0; step < kinds; ++step) {
        for (std::size_t k = 0; k < kinds; ++k) {
          if ((reached >> k) & 1U) reached |= waits_for[k];
        }
      }
      if ((reached >> from) & 1U) return true;
    }
    return false;
  }

  /// The shortest circle of waits through `start` among the vehicles of `waiting` not yet
  /// moved, `start` first, each vehicle followed by one whose place is of the kind it waits
  /// for (`start` when it can close the circle, else the first such in `waiting`'s order);
  /// empty when there is none. Each kind's vehicles join the search once, when a vehicle
  /// first waits for that kind, so a search costs one pass over `waiting` a kind.
  [[nodiscard]] std::vector<std::size_t> circle_of_waits(std::size_t start, const std::vector<std::size_t>& waiting,
                                                         const std::vector<bool>& moved) const {
    constexpr std::size_t kUnseen = static_cast<std::size_t>(-1);
    std::vector<std::size_t> came_from(vehicles_.size(), kUnseen);
    std::array<bool, static_cast<std::size_t>(kStationKindCount)> kind_searched{};
    std::vector<std::size_t> frontier{start};
    came_from[start] = start;
    for (std::size_t head = 0; head < frontier.size(); ++head) {
      const std::size_t v = frontier[head];
      const StationKind wanted = *next_kind(vehicles_[v]);
      if (v != start && wanted == kind_of_place(start)) {
        std::vector<std::size_t> circle;
        for (std::size_t at = v; at != start; at = came_from[at]) circle.push_back(at);
        circle.push_back(start);
        std::reverse(circle.begin(), circle.end());
        return circle;
      }
      if (std::exchange(kind_searched[static_cast<std::size_t>(wanted)], true)) continue;
      for (std::size_t u : waiting) {
        if (moved[u] || came_from[u] != kUnseen || kind_of_place(u) != wanted) continue;
        came_from[u] = v;
        frontier.push_back(u);
      }
    }
    return {};
  }

  /// Plans every vehicle of `circle` into the place of the one after it (the last into the
  /// first's), trying each vehicle as the first planned; keeps the first set of paths that
  /// all arrive and leave in time, else puts the reservation table back.
  bool move_circle(const std::vector<std::size_t>& circle) {
    const std::size_t n = circle.size();
    const ReservationTable before = *scratch_.table;
    std::vector<PathPlan> plans(n);
    for (std::size_t first = 0; first < n; ++first) {
      bool reached = true;
      for (std::size_t step = 0; step < n && reached; ++step) {
        const std::size_t at = (first + step) % n;
        const PathQuery q = query_for(vehicles_[circle[at]], vehicles_[circle[(at + 1) % n]].station);
        plans[at] = scratch_.astar->plan(yard_, q, *scratch_.table);
        result_.expansions += plans[at].expansions;
        reached = plans[at].reached;
        if (reached) SpaceTimeAStar::reserve(q, plans[at], *scratch_.table);
      }
      if (reached && each_leaves_before_followed(plans)) {
        for (std::size_t at = 0; at < n; ++at) {
          const std::size_t i = circle[at];
          VehicleState w = vehicles_[i];
          w.path.clear();
          w.plan_blocked = false;
          w.assignment = vehicles_[circle[(at + 1) % n]].station;
          result_.next[i] = take_plan(i, w, plans[at]);
        }
        return true;
      }
      *scratch_.table = before;
    }
    return false;
  }

  /// A station admits by the states of the tick before, so each vehicle of a circle must be
  /// out of its place at least one tick before the one taking it is inside.
  [[nodiscard]] static bool each_leaves_before_followed(const std::vector<PathPlan>& plans) {
    const auto first_on_road = [](const PathPlan& p) {
      return std::find_if(p.cells.begin(), p.cells.end(), [](int c) { return c >= 0; }) - p.cells.begin();
    };
    const auto first_inside = [&](const PathPlan& p) {
      const auto road = p.cells.begin() + first_on_road(p);
      return std::find_if(road, p.cells.end(), [](int c) { return c < 0; }) - p.cells.begin();
    };
    for (std::size_t at = 0; at < plans.size(); ++at) {
      if (first_on_road(plans[(at + 1) % plans.size()]) >= first_inside(plans[at])) return false;
    }
    return true;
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
  std::vector<StationId> claim_;        ///< the place counted for each mover, or kNoStation
  std::vector<bool> early_;             ///< movers that claimed the bottleneck ahead of their order
  std::vector<int> used_;               ///< places taken or counted, by station
  std::vector<int> wanted_;             ///< movers wanting each kind next, by kind
  std::vector<std::int64_t> priority_;  ///< equation (1) of the vehicles planned, by index
  std::uint32_t in_yard_ = 0;           ///< vehicles on the road or in a station
  std::uint32_t fallbacks_ = 0;         ///< parking places kept for early bottleneck vehicles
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
