#include "path_query.hpp"

#include "yard/core/station_rules.hpp"

namespace yard::core {

PathQuery path_query(const Yard& yard, const Snapshot& s, const OrchestratedConfig& config, const VehicleState& v,
                     StationId target) {
  const Tick k = s.tick;
  PathQuery q;
  q.vehicle = v.vehicle;
  q.start_tick = k - 1;
  q.target = target;
  q.horizon = config.horizon;
  q.wait_slack = config.wait_slack;
  if (is_on_road(v)) {
    q.start_cell = yard.index(v.cell);
  } else {
    q.entry_cell = yard.index(is_inside(v) ? yard.station(v.station).exit : yard.entrance());
  }
  if (target != kToExit) {
    if (admits(s.stations[target], v.vehicle)) {
      q.earliest_inside = k;
      q.admission_certain = true;
    } else {
      q.earliest_inside = v.entry_request == target ? k + 1 : k + 2;
    }
  }
  return q;
}

}  // namespace yard::core
