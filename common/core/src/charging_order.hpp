#pragma once
/// The order in which vehicles get charging's bays when charging is the bottleneck (the
/// adaptive policy's rule 4, docs/design.md). Only charging's task time is known ahead (the
/// charge a vehicle needs): the vehicles that can still leave before the arrival window ends
/// go first, shortest charge first, so that the most vans leave in the peak, then the rest
/// longest charge first, so that the last charges end together; after the window each bay
/// being filled goes to the charge that lets every charge still to come end soonest
/// (bay_schedule.hpp). Pure; integer ticks only, so every agent orders alike.

#include <array>
#include <cstddef>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/units.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

/// What the order reads besides the vehicles: the tick, the end of the arrival window, and
/// the adaptive task order of the yard.
struct ChargingOrderContext {
  Tick now = 0;
  Tick peak_end = 0;
  std::array<StationKind, 4> task_order{};
};

/// `ids` (indexes into `vehicles`, all wanting charging next) in the order they get bays.
/// `place` is what charging_schedule takes, read only after the window (it may be empty
/// before); `handing_over_at` the stations whose next bay to free is handed over now (rule 7).
std::vector<std::size_t> charging_order(const Yard& yard, const ChargingOrderContext& context,
                                        const std::vector<VehicleState>& vehicles, const std::vector<StationId>& place,
                                        std::vector<std::size_t> ids, const std::vector<StationId>& handing_over_at);

}  // namespace yard::core
