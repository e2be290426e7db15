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
  bays.insert(bays.end(), schedule.handing_over.begin(), schedule.handing_over.end());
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
  // The bays being filled: the free ones (open now), then the ones handed over as they free.
  std::vector<Tick> opening(schedule.free_bays, schedule.now);
  opening.insert(opening.end(), schedule.handing_over.begin(), schedule.handing_over.end());
  const std::size_t slots = std::min(opening.size(), candidates.size());
  for (std::size_t slot = 0; slot < slots; ++slot) {
    // Everything still to start after this bay's task: `later` and the candidates not chosen.
    std::vector<Tick> pool = schedule.later;
    for (std::size_t c : by_length) {
      if (!chosen[c]) pool.push_back(candidates[c]);
    }
    pool = longest_first(std::move(pool));
    // The bays as this slot sees them; free_at[busy.size()] is the bay being filled.
    std::vector<Tick> free_at = busy;
    free_at.insert(free_at.end(), opening.begin() + static_cast<std::ptrdiff_t>(slot), opening.end());
    std::size_t best = kSkipNone;
    Tick best_end = 0;
    Tick tried = -1;
    for (std::size_t c : by_length) {
      // Candidates of one length give one schedule: the first of them stands for all.
      if (chosen[c] || candidates[c] == tried) continue;
      const Tick length = candidates[c];
      tried = length;
      free_at[busy.size()] = opening[slot] + length;
      const auto at = std::lower_bound(pool.begin(), pool.end(), length, std::greater<>{});
      const Tick end = list_schedule_end(free_at, pool, static_cast<std::size_t>(at - pool.begin()), schedule.now);
      if (best == kSkipNone || end < best_end) {
        best = c;
        best_end = end;
      }
    }
    chosen[best] = true;
    order.push_back(best);
    busy.push_back(opening[slot] + candidates[best]);
  }
  for (std::size_t c : by_length) {
    if (!chosen[c]) order.push_back(c);
  }
  return order;
}

BaySchedule charging_schedule(const Yard& yard, Tick now, const std::vector<VehicleState>& vehicles,
                              const std::vector<StationId>& place, const std::vector<std::size_t>& candidates,
                              const std::vector<StationId>& handing_over_at) {
  std::vector<bool> candidate(vehicles.size(), false);
  for (std::size_t i : candidates) candidate[i] = true;
  const std::size_t stations = yard.stations().size();
  // Per charging station: when each occupant's bay frees, and the vehicles heading there
  // (arrival tick, charge), which take its empty bays first and then the bays freeing soonest.
  std::vector<std::vector<Tick>> releases(stations);
  std::vector<std::vector<std::pair<Tick, Tick>>> heading(stations);
  BaySchedule schedule;
  schedule.now = now;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleState& v = vehicles[i];
    if (candidate[i]) continue;
    const bool to_charging = place[i] < stations && yard.station(place[i]).kind == StationKind::charging;
    if (to_charging && is_inside(v)) {
      releases[place[i]].push_back(v.task_done ? now : std::max(now, v.status_since + v.charge_remaining));
    } else if (to_charging) {
      heading[place[i]].emplace_back(now + static_cast<Tick>(v.path.size()), v.charge_remaining);
    } else if (!v.failed_inspection && (v.remaining & task_bit(StationKind::charging)) != 0) {
      schedule.later.push_back(v.charge_remaining);
    }
  }
  for (std::size_t s = 0; s < stations; ++s) {
    if (yard.stations()[s].kind != StationKind::charging) continue;
    auto& occupied = releases[s];
    std::sort(occupied.begin(), occupied.end());
    const auto capacity = static_cast<std::size_t>(yard.stations()[s].capacity);
    std::size_t empty = capacity > occupied.size() ? capacity - occupied.size() : 0;
    std::sort(heading[s].begin(), heading[s].end());
    std::size_t next_release = 0;
    for (const auto& [arrival, charge] : heading[s]) {
      Tick start = arrival;
      if (empty > 0) {
        --empty;
      } else if (next_release < occupied.size()) {
        start = std::max(arrival, occupied[next_release++]);
      }
      schedule.busy_until.push_back(start + charge);
    }
    const bool handing_over =
        std::find(handing_over_at.begin(), handing_over_at.end(), static_cast<StationId>(s)) != handing_over_at.end();
    if (handing_over && empty == 0 && next_release < occupied.size()) {
      schedule.handing_over.push_back(occupied[next_release++]);
    }
    schedule.busy_until.insert(schedule.busy_until.end(), occupied.begin() + static_cast<std::ptrdiff_t>(next_release),
                               occupied.end());
    schedule.free_bays += empty;
  }
  std::sort(schedule.handing_over.begin(), schedule.handing_over.end());
  return schedule;
}

}  // namespace yard::core
