#pragma once
/// Space-Time A* over the yard's one-way road graph with a reservation table: vertex and
/// edge (swap) conflicts, waiting, goal-hold, and a total order on open nodes
/// (f, h, cell, tick) so that equal-cost plans never depend on heap order.
/// Not thread-safe: use one planner per thread.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "yard/core/messages.hpp"

namespace yard::core {

inline constexpr VehicleId kNobody = std::numeric_limits<VehicleId>::max();

/// Who occupies which road cell at which absolute tick. Clearing costs only what was touched.
class ReservationTable {
 public:
  explicit ReservationTable(int cell_count);
  void clear();
  void reserve(int cell, Tick tick, VehicleId vehicle);
  /// `vehicle` stays in `cell` from `from` on, forever (end of a path on the road, or an
  /// obstacle that is not planned yet).
  void hold(int cell, Tick from, VehicleId vehicle);
  void release_hold(int cell);
  [[nodiscard]] VehicleId occupant(int cell, Tick tick) const;
  [[nodiscard]] bool is_free(int cell, Tick tick) const { return occupant(cell, tick) == kNobody; }
  /// Free at `tick` and at every later tick.
  [[nodiscard]] bool free_from(int cell, Tick tick) const;

 private:
  struct Slot {
    std::vector<std::pair<Tick, VehicleId>> reserved;
    Tick last = std::numeric_limits<Tick>::min();
    Tick hold_from = std::numeric_limits<Tick>::max();
    VehicleId hold_vehicle = kNobody;
    bool touched = false;
  };
  std::vector<Slot> slots_;
  std::vector<int> touched_;
  Slot& touch(int cell);
};

struct PathQuery {
  VehicleId vehicle = 0;
  Tick start_tick = 0;             ///< tick of the start position
  int start_cell = -1;             ///< road cell index, or -1 when starting off-road (in a bay, outside)
  int entry_cell = -1;             ///< off-road start: the road cell it may appear at (station exit, entrance)
  StationId target = kToExit;      ///< enter this station at its gate, or kToExit
  Tick earliest_inside = 0;        ///< station target: first tick the vehicle may be inside
  bool admission_certain = false;  ///< else the gate stays reserved one tick more, for safety
  Tick horizon = 250;              ///< ticks after start_tick the search may look
  Tick wait_slack = 64;            ///< ticks of waiting allowed beyond the free-road time
};

struct PathPlan {
  /// Positions for start_tick+1, start_tick+2, ...: a road cell index, or -1 off-road
  /// (still inside / outside at the start, or inside the target station / gone at the end).
  std::vector<int> cells;
  bool reached = false;   ///< false: a partial path to the best place it may hold
  Tick gate_release = 0;  ///< station target: last tick the gate is reserved
  std::size_t expansions = 0;
};

class SpaceTimeAStar {
 public:
  SpaceTimeAStar(int cell_count, Tick max_horizon);
  /// Plans one vehicle against `reservations` (which must not hold its own start cell).
  /// `yard` must have the cell count the planner was made for.
  PathPlan plan(const Yard& yard, const PathQuery& query, const ReservationTable& reservations);
  [[nodiscard]] int cell_count() const { return cell_count_; }
  [[nodiscard]] Tick max_horizon() const { return max_horizon_; }
  /// Adds `plan` of `query` to `reservations`: every position, the gate until it is
  /// released, and a hold at the end of a partial path on the road.
  static void reserve(const PathQuery& query, const PathPlan& plan, ReservationTable& reservations);

 private:
  struct Node {
    int node;
    int rel;  // ticks after start
    int parent;
  };
  int cell_count_;
  Tick max_horizon_;
  int offroad_;  // node id of "off the road"
  /// visited_[t][cell] == generation_ marks a state this search has reached. One byte a
  /// state keeps the table small enough to stay in cache and out of a vehicle computer's
  /// memory budget (the medium yard's was 428 KB at four bytes); the table is cleared once
  /// every 255 searches when the generation wraps.
  std::vector<std::uint8_t> visited_;
  std::uint8_t generation_ = 0;
  std::vector<Node> arena_;
};

/// Planner memory kept between ticks: one reservation table and one search, sized for one
/// yard and horizon. Not thread-safe: one planning thread owns it.
struct PlannerScratch {
  std::unique_ptr<ReservationTable> table;
  std::unique_ptr<SpaceTimeAStar> astar;

  /// Makes the table and search anew when `yard`'s size or `horizon` differ from the last
  /// call's, and clears the table. Call once before each tick's planning.
  void prepare(const Yard& yard, Tick horizon);
};

/// The calling thread's own scratch, for callers that keep none of their own. Lives as long
/// as the thread.
PlannerScratch& thread_scratch();

}  // namespace yard::core
