#include "yard/sim/summary.hpp"

#include <iomanip>

namespace yard::sim {

const char* to_string(RunResult result) {
  switch (result) {
    case RunResult::completed:
      return "completed";
    case RunResult::facility_failure:
      return "facility_failure";
    case RunResult::gridlock:
      return "gridlock";
  }
  return "?";
}

nlohmann::ordered_json to_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["yard"] = s.yard;
  j["demand"] = s.demand;
  j["policy"] = core::to_string(s.policy);
  j["model"] = core::to_string(s.model);
  j["seed"] = s.seed;
  j["policy_hash"] = s.policy_hash;
  j["result"] = to_string(s.result);
  j["end_tick"] = s.end_tick;
  j["failure_tick"] = s.failure_tick >= 0 ? nlohmann::ordered_json(s.failure_tick) : nlohmann::ordered_json(nullptr);
  j["cause"] = s.cause;
  j["arrivals"] = s.arrivals;
  j["exited"] = s.exited;
  j["exited_in_window"] = s.exited_in_window;
  j["failed_inspections"] = s.failed_inspections;
  j["waited_outside"] = s.waited_outside;
  j["throughput_window"] = s.throughput_window;
  j["throughput_drain"] = s.throughput_drain;
  j["mean_time_in_yard_s"] = s.mean_time_in_yard_s;
  j["distance_m"] = s.distance_m;
  nlohmann::ordered_json u;
  for (int k = 0; k < core::kStationKindCount; ++k) {
    u[core::to_string(static_cast<core::StationKind>(k))] = s.utilization[static_cast<std::size_t>(k)];
  }
  j["utilization"] = u;
  j["bottleneck"] = core::to_string(s.bottleneck);
  j["bottleneck_utilization"] = s.bottleneck_utilization >= 0.0 ? nlohmann::ordered_json(s.bottleneck_utilization)
                                                                : nlohmann::ordered_json(nullptr);
  j["collisions"] = s.collisions;
  j["capacity_violations"] = s.capacity_violations;
  j["illegal_moves"] = s.illegal_moves;
  j["replans"] = s.replans;
  j["stalled_ticks"] = s.stalled_ticks;
  j["behind_resends"] = s.behind_resends;
  j["stale_vehicle_ticks"] = s.stale_vehicle_ticks;
  j["stopped_vehicles"] = s.stopped_vehicles;
  j["recovered_vehicles"] = s.recovered_vehicles;
  j["stale_station_ticks"] = s.stale_station_ticks;
  j["stopped_stations"] = s.stopped_stations;
  j["recovered_stations"] = s.recovered_stations;
  if (!s.incidents.empty()) j["incidents"] = s.incidents;
  auto& rejected = j["rejected"];
  rejected["total"] = s.rejected.total();
  for (std::size_t i = 0; i < transport::kRejectionKinds; ++i) {
    if (s.rejected.by_reason[i] > 0)
      rejected[transport::to_string(static_cast<transport::Rejection>(i))] = s.rejected.by_reason[i];
  }
  if (s.faults.received > 0) {
    j["faults"] = {{"received", s.faults.received},
                   {"dropped", s.faults.dropped},
                   {"duplicated", s.faults.duplicated},
                   {"reordered", s.faults.reordered},
                   {"delayed", s.faults.delayed}};
  }
  j["join_s"] = s.join_s;
  if (s.open_roster) {
    j["hosts_joined"] = s.hosts_joined;
    j["roster_wait_s"] = s.roster_wait_s;
  }
  j["tick_p50_ms"] = s.tick_p50_ms;
  j["tick_p99_ms"] = s.tick_p99_ms;
  j["state_bytes_per_vehicle_tick"] = s.state_bytes_per_vehicle_tick;
  return j;
}

void print_text(std::ostream& out, const RunSummary& s) {
  out << std::fixed << std::setprecision(2);
  out << "yard " << s.yard << ", demand " << s.demand << ", policy " << core::to_string(s.policy);
  if (s.model != core::Model::yardmesh) out << " (model " << core::to_string(s.model) << ")";
  out << ", seed " << s.seed << "\n";
  out << "  result              " << to_string(s.result);
  if (s.failure_tick >= 0) {
    out << " at tick " << s.failure_tick << " (" << core::seconds_from_ticks(s.failure_tick) / 3600.0
        << " h): " << s.cause;
  }
  out << "\n";
  out << "  arrivals            " << s.arrivals << " (" << s.waited_outside << " waited outside the entrance)\n";
  out << "  exited              " << s.exited << " (" << s.exited_in_window << " within the 5 h window), "
      << s.failed_inspections << " failed inspection\n";
  out << "  throughput          " << s.throughput_window << " vehicles/h in the window, " << s.throughput_drain
      << " vehicles/h first arrival to last exit\n";
  out << "  mean time in yard   " << s.mean_time_in_yard_s / 60.0 << " min\n";
  out << "  distance driven     " << s.distance_m / 1000.0 << " km\n";
  out << "  utilization        ";
  for (int k = 0; k < core::kStationKindCount; ++k) {
    out << " " << core::to_string(static_cast<core::StationKind>(k)) << " "
        << 100.0 * s.utilization[static_cast<std::size_t>(k)] << "%";
  }
  out << "\n";
  out << "  bottleneck          " << core::to_string(s.bottleneck);
  if (s.bottleneck_utilization >= 0.0)
    out << ", " << 100.0 * s.bottleneck_utilization << "% of its bay time at work while it was in demand\n";
  else
    out << ", never full\n";
  if (s.tick_p50_ms > 0.0) {
    out << "  joined              every participant matched after " << s.join_s << " s\n";
    if (s.open_roster) {
      out << "  open roster         " << s.hosts_joined << " hosts in all; " << s.roster_wait_s
          << " s waited for the host of an arriving vehicle\n";
    }
    out << "  lockstep tick       p50 " << s.tick_p50_ms << " ms, p99 " << s.tick_p99_ms << " ms; "
        << s.state_bytes_per_vehicle_tick << " bytes of VehicleState per vehicle and tick; " << s.stalled_ticks
        << " stalled tick(s) recovered by sending again\n";
  }
  if (s.stale_vehicle_ticks > 0) {
    out << "  late vehicles       " << s.stale_vehicle_ticks
        << " vehicle-tick(s) stale: a state missed its tick and everyone planned around it\n";
  }
  if (s.stale_station_ticks > 0) {
    out << "  late stations       " << s.stale_station_ticks
        << " station-tick(s) stale: a status missed its tick and the station admitted nobody new\n";
  }
  if (s.stopped_vehicles > 0) {
    out << "  agents lost         " << s.stopped_vehicles << " vehicle(s) stopped as obstacles, "
        << s.recovered_vehicles << " recovered\n";
  }
  if (s.stopped_stations > 0) {
    out << "  stations lost       " << s.stopped_stations << " station(s) stopped admitting, " << s.recovered_stations
        << " recovered\n";
  }
  if (s.behind_resends > 0) {
    out << "  hosts left behind   " << s.behind_resends
        << " tick(s) sent again to a host that had stopped deciding on them\n";
  }
  if (!s.incidents.empty()) {
    for (const auto& line : s.incidents) out << "                      " << line << "\n";
  }
  if (s.rejected.total() > 0) out << "  dropped as invalid  " << s.rejected.describe() << "\n";
  if (s.faults.dropped + s.faults.duplicated + s.faults.reordered + s.faults.delayed > 0) {
    out << "  injected faults     " << s.faults.dropped << " dropped, " << s.faults.duplicated << " duplicated, "
        << s.faults.reordered << " reordered, " << s.faults.delayed << " delayed of " << s.faults.received
        << " samples received; " << s.stalled_ticks << " stalled tick(s)\n";
  }
  out << "  collisions          " << s.collisions << ", capacity violations " << s.capacity_violations
      << ", illegal moves " << s.illegal_moves << "\n";
}

}  // namespace yard::sim
