// The world's measures of how busy the yard's bottleneck is (RunSummary::bottleneck_utilization).
#include "yard/core/station_rules.hpp"
#include "yard/sim/world.hpp"

namespace yard::sim {

void World::measure_bottleneck(core::Tick k, const std::vector<core::VehicleState>& states) {
  const core::StationKind kind = summary_.bottleneck;
  auto in_bottleneck = [&](const core::VehicleState& v) {
    return core::is_inside(v) && v.station < yard_.stations().size() && yard_.station(v.station).kind == kind;
  };
  int taken = 0;
  int working = 0;
  for (const auto& s : states) {
    if (!in_bottleneck(s)) continue;
    ++taken;
    if (!s.task_done) ++working;
    const auto& record = vehicles_[s.vehicle];
    if (!record.has_last || !in_bottleneck(record.last) || record.last.station != s.station) bottleneck_last_start_ = k;
  }
  if (bottleneck_full_since_ < 0 && taken >= yard_.capacity_of(kind)) bottleneck_full_since_ = k;
  if (bottleneck_full_since_ >= 0) bottleneck_working_.push_back(working);
}

}  // namespace yard::sim
