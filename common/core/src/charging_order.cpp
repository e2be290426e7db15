#include "charging_order.hpp"

#include <algorithm>
#include <utility>

#include "yard/core/bay_schedule.hpp"

namespace yard::core {
namespace {

Tick mean_task_ticks(StationKind kind) {
  return ticks_from_seconds(mean_service_minutes(kind) * 60.0);
}

/// After the arrival window every charge still to come is known (the queue outside
/// included): the bays being filled go to the charges that let all of them end soonest.
std::vector<std::size_t> finish_soonest(const Yard& yard, Tick now, const std::vector<VehicleState>& vehicles,
                                        const std::vector<StationId>& place, const std::vector<std::size_t>& ids,
                                        const std::vector<StationId>& handing_over_at) {
  const BaySchedule schedule = charging_schedule(yard, now, vehicles, place, ids, handing_over_at);
  std::vector<Tick> needs;
  for (std::size_t i : ids) needs.push_back(vehicles[i].charge_remaining);
  std::vector<std::size_t> ordered;
  for (std::size_t at : finish_soonest_order(schedule, needs)) ordered.push_back(ids[at]);
  return ordered;
}

}  // namespace

std::vector<std::size_t> charging_order(const Yard& yard, const ChargingOrderContext& context,
                                        const std::vector<VehicleState>& vehicles, const std::vector<StationId>& place,
                                        std::vector<std::size_t> ids, const std::vector<StationId>& handing_over_at) {
  std::vector<std::pair<int, Tick>> key(vehicles.size());
  for (std::size_t i : ids) {
    const auto& v = vehicles[i];
    Tick after = 0;
    for (StationKind kind : context.task_order) {
      if (kind != StationKind::charging && (v.remaining & task_bit(kind)) != 0) after += mean_task_ticks(kind);
    }
    const bool leaves_in_peak = context.now + v.charge_remaining + after <= context.peak_end;
    key[i] = {leaves_in_peak ? 0 : 1, leaves_in_peak ? v.charge_remaining : -v.charge_remaining};
  }
  std::stable_sort(ids.begin(), ids.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  if (context.now > context.peak_end && !ids.empty()) {
    ids = finish_soonest(yard, context.now, vehicles, place, ids, handing_over_at);
  }
  return ids;
}

}  // namespace yard::core
