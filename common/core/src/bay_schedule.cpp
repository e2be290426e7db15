#include "yard/core/bay_schedule.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <queue>

#include "yard/core/station_rules.hpp"

namespace yard::core {
namespace {

constexpr std::size_t kSkipNone = static_cast<std::size_t>(-1);

/// Longest-first list scheduling of `tasks` (sorted longest first) onto bays that free at
/// `free_at`, leaving out the task at index `skip`: the tick the last bay is done.
Tick list_schedule_end(std::vector<Tick> free_at, const std::vector<Tick>& tasks, std::size_t skip, Tick now) {
  if (free_at.empty()) return now;
  Tick end = *std::max_element(free_at.begin(), free_at.end());
  std::priority_queue<Tick, std::vector<Tick>, std::greater<>> bays(std::greater<>{}, std::move(free_at));
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (i == skip) continue;
    const Tick done = bays.top() + tasks[i];
    bays.pop();
    bays.push(done);
    end = std::max(end, done);
  }
  return end;
}

std::vector<Tick> bays_of(const BaySchedule& schedule) {
  std::vector<Tick> bays = schedule.busy_until;
  bays.insert(bays.end(), schedule.free_bays, schedule.now);
  return bays;
}

std::vector<Tick> longest_first(std::vector<Tick> tasks) {
  std::sort(tasks.begin(), tasks.end(), std::greater<>{});
  return tasks;
}

}  // namespace

Tick longest_first_end(const BaySchedule& schedule, const std::vector<Tick>& tasks) {
  return list_schedule_end(bays_of(schedule), longest_first(tasks), kSkipNone, schedule.now);
}

std::vector<std::size_t> finish_soonest_order(const BaySchedule& schedule, const std::vector<Tick>& candidates) {
  std::vector<std::size_t> by_length(candidates.size());
  std::iota(by_length.begin(), by_length.end(), std::size_t{0});
  std::stable_sort(by_length.begin(), by_length.end(),
                   [&](std::size_t a, std::size_t b) { return candidates[a] > candidates[b]; });

  std::vector<Tick> busy = schedule.busy_until;
  std::vector<bool> chosen(candidates.size(), false);
  std::vector<std::size_t> order;
  const std::size_t slots = std::min(schedule.free_bays, candidates.size());
  for (std::size_t slot = 0; slot < slots; ++slot) {
    // Everything still to start after this bay's task: `later` and the candidates not chosen.
    std::vector<Tick> pool = schedule.later;
    for (std::size_t c : by_length) {
      if (!chosen[c]) pool.push_back(candidates[c]);
    }
    pool = longest_first(std::move(pool));
    // The bays as this slot sees them; free_at[busy.size()] is the free bay being filled.
    std::vector<Tick> free_at = busy;
    free_at.insert(free_at.end(), schedule.free_bays - slot, schedule.now);
    std::size_t best = kSkipNone;
    Tick best_end = 0;
    Tick tried = -1;
    for (std::size_t c : by_length) {
      // Candidates of one length give one schedule: the first of them stands for all.
      if (chosen[c] || candidates[c] == tried) continue;
      const Tick length = candidates[c];
      tried = length;
      free_at[busy.size()] = schedule.now + length;
      const auto at = std::lower_bound(pool.begin(), pool.end(), length, std::greater<>{});
      const Tick end = list_schedule_end(free_at, pool, static_cast<std::size_t>(at - pool.begin()), schedule.now);
      if (best == kSkipNone || end < best_end) {
        best = c;
        best_end = end;
      }
    }
    chosen[best] = true;
    order.push_back(best);
    busy.push_back(schedule.now + candidates[best]);
  }
  for (std::size_t c : by_length) {
    if (!chosen[c]) order.push_back(c);
  }
  return order;
}

BaySchedule charging_schedule(const Yard& yard, Tick now, const std::vector<VehicleState>& vehicles,
                              const std::vector<StationId>& place, const std::vector<std::size_t>& candidates) {
  std::vector<bool> candidate(vehicles.size(), false);
  for (std::size_t i : candidates) candidate[i] = true;
  const auto charging = [&](StationId s) {
    return s < yard.stations().size() && yard.station(s).kind == StationKind::charging;
  };
  BaySchedule schedule;
  schedule.now = now;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleState& v = vehicles[i];
    if (candidate[i]) continue;
    if (charging(place[i]) && is_inside(v)) {
      schedule.busy_until.push_back(v.task_done ? now : std::max(now, v.status_since + v.charge_remaining));
    } else if (charging(place[i])) {
      schedule.busy_until.push_back(now + static_cast<Tick>(v.path.size()) + v.charge_remaining);
    } else if (!v.failed_inspection && (v.remaining & task_bit(StationKind::charging)) != 0) {
      schedule.later.push_back(v.charge_remaining);
    }
  }
  const auto capacity = static_cast<std::size_t>(yard.capacity_of(StationKind::charging));
  schedule.free_bays = capacity > schedule.busy_until.size() ? capacity - schedule.busy_until.size() : 0;
  return schedule;
}

}  // namespace yard::core
