#pragma once
/// Which waiting vehicle takes a free bay when every task still to come at a kind is known
/// (charging after the arrival window: each vehicle's charge need is in the snapshot). Longest
/// first alone leaves the last charges spread over up to a charge's length; choosing, for each
/// free bay, the task that lets the longest-first schedule of all the others end soonest brings
/// the last ends together. Integer ticks only, so every agent orders alike. Pure; thread-safe.

#include <cstddef>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/units.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

/// The bays of one kind and the tasks still to be done there, in ticks.
struct BaySchedule {
  Tick now = 0;
  std::vector<Tick> busy_until;  ///< when each taken (or counted) bay becomes free, each >= now
  std::size_t free_bays = 0;     ///< bays free at `now`
  /// Bays still taken whose next occupant is chosen now: when each frees, ascending.
  std::vector<Tick> handing_over;
  std::vector<Tick> later;  ///< lengths of the tasks of vehicles that cannot start now
};

/// The tick the last task ends if `tasks` are started longest first, each on the bay that
/// frees first (list scheduling, no gaps); `schedule.now` when there are no bays.
Tick longest_first_end(const BaySchedule& schedule, const std::vector<Tick>& tasks);

/// The order in which `candidates` (task lengths of the vehicles that may start now) take
/// bays: first the ones for the free bays and then for the bays handed over (in the order
/// they free), each chosen as the task whose start on that bay lets the longest-first
/// schedule of every other task (the other candidates and `later`) end soonest, ties to the
/// longer task and then to the earlier candidate; then the rest longest first, ties by
/// candidate order. Returns indexes into `candidates`.
std::vector<std::size_t> finish_soonest_order(const BaySchedule& schedule, const std::vector<Tick>& candidates);

/// Charging's bays at tick `now` and the charges still to come: `place[i]` is the station
/// vehicles[i] is in, heads for or has been counted for (kNoStation: none). A vehicle in a
/// charging bay frees it when its charge ends (at once when done). Vehicles heading for a
/// station take its empty bays first, then the bays that free soonest, in the order they
/// arrive (after their paths), and keep them for their charge. At each station of
/// `handing_over_at` the next bay to free after that is handed over (BaySchedule::
/// handing_over). Every other vehicle with charging left, except those in `candidates`
/// (indexes into `vehicles`) and those parked for good, is a task `later`.
BaySchedule charging_schedule(const Yard& yard, Tick now, const std::vector<VehicleState>& vehicles,
                              const std::vector<StationId>& place, const std::vector<std::size_t>& candidates,
                              const std::vector<StationId>& handing_over_at = {});

}  // namespace yard::core
