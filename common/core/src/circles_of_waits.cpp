#include "circles_of_waits.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include "bay_handovers.hpp"

namespace yard::core {

namespace {

constexpr auto kKinds = static_cast<std::size_t>(kStationKindCount);

std::size_t kind_index(StationKind kind) {
  return static_cast<std::size_t>(kind);
}

/// Whether the kinds held and the kinds wanted close a circle: a closure over five kinds, so
/// that the search among vehicles runs only when it can succeed.
bool kinds_wait_in_circle(const std::vector<WaitingVehicle>& waiting) {
  std::array<std::uint8_t, kKinds> wants{};  // bit per kind wanted, by kind held
  for (const WaitingVehicle& w : waiting)
    wants[kind_index(w.holds)] |= static_cast<std::uint8_t>(1U << kind_index(w.wants));
  for (std::size_t from = 0; from < kKinds; ++from) {
    std::uint8_t reached = wants[from];
    for (std::size_t step = 0; step < kKinds; ++step) {
      for (std::size_t k = 0; k < kKinds; ++k) {
        if ((reached >> k) & 1U) reached |= wants[k];
      }
    }
    if ((reached >> from) & 1U) return true;
  }
  return false;
}

/// Breadth first from `start`: the follower of a vehicle is `start` when it can close the
/// circle, else the first vehicle not yet seen whose place is of the kind it wants. Each
/// kind's vehicles join the search once, so a search costs one pass over `waiting` a kind.
std::vector<std::size_t> circle_through(std::size_t start, const std::vector<WaitingVehicle>& waiting,
                                        const std::vector<bool>& moved) {
  constexpr std::size_t kUnseen = static_cast<std::size_t>(-1);
  std::vector<std::size_t> came_from(waiting.size(), kUnseen);
  std::array<bool, kKinds> kind_searched{};
  std::vector<std::size_t> frontier{start};
  came_from[start] = start;
  for (std::size_t head = 0; head < frontier.size(); ++head) {
    const std::size_t v = frontier[head];
    const StationKind wanted = waiting[v].wants;
    if (v != start && wanted == waiting[start].holds) {
      std::vector<std::size_t> circle;
      for (std::size_t i = v; i != start; i = came_from[i]) circle.push_back(i);
      circle.push_back(start);
      std::reverse(circle.begin(), circle.end());
      return circle;
    }
    if (std::exchange(kind_searched[kind_index(wanted)], true)) continue;
    for (std::size_t u = 0; u < waiting.size(); ++u) {
      if (moved[u] || came_from[u] != kUnseen || waiting[u].holds != wanted) continue;
      came_from[u] = v;
      frontier.push_back(u);
    }
  }
  return {};
}

bool each_leaves_before_followed(const std::vector<PathPlan>& plans) {
  const auto first_on_road = [](const PathPlan& p) {
    return std::find_if(p.cells.begin(), p.cells.end(), [](int c) { return c >= 0; }) - p.cells.begin();
  };
  const auto first_inside = [&](const PathPlan& p) {
    const auto road = p.cells.begin() + first_on_road(p);
    return std::find_if(road, p.cells.end(), [](int c) { return c < 0; }) - p.cells.begin();
  };
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (first_on_road(plans[(i + 1) % plans.size()]) + kRoadToInsideTicks > first_inside(plans[i])) return false;
  }
  return true;
}

}  // namespace

void for_each_circle_of_waits(const std::vector<WaitingVehicle>& waiting,
                              const std::function<bool(const std::vector<std::size_t>&)>& try_move) {
  if (!kinds_wait_in_circle(waiting)) return;
  std::vector<bool> moved(waiting.size(), false);
  for (std::size_t start = 0; start < waiting.size(); ++start) {
    if (moved[start]) continue;
    const std::vector<std::size_t> circle = circle_through(start, waiting, moved);
    if (circle.empty() || !try_move(circle)) continue;
    for (std::size_t i : circle) moved[i] = true;
  }
}

std::optional<std::vector<PathPlan>> plan_circle(const Yard& yard, const std::vector<PathQuery>& queries,
                                                 SpaceTimeAStar& astar, ReservationTable& table,
                                                 std::size_t& expansions) {
  const std::size_t n = queries.size();
  const ReservationTable before = table;
  std::vector<PathPlan> plans(n);
  for (std::size_t first = 0; first < n; ++first) {
    bool reached = true;
    for (std::size_t step = 0; step < n && reached; ++step) {
      const std::size_t i = (first + step) % n;
      plans[i] = astar.plan(yard, queries[i], table);
      expansions += plans[i].expansions;
      reached = plans[i].reached;
      if (reached) SpaceTimeAStar::reserve(queries[i], plans[i], table);
    }
    if (reached && each_leaves_before_followed(plans)) return plans;
    table = before;
  }
  return std::nullopt;
}

}  // namespace yard::core
