#pragma once
/// What one run measured, and how it is printed.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "yard/core/messages.hpp"
#include "yard/transport/fault_bus.hpp"
#include "yard/transport/validation.hpp"

namespace yard::sim {

enum class RunResult : std::uint8_t { completed, facility_failure, gridlock };
const char* to_string(RunResult result);

struct RunSummary {
  std::string yard;
  std::uint32_t demand = 0;
  core::PolicyKind policy = core::PolicyKind::orchestrated;
  core::Model model = core::Model::yardmesh;
  std::uint64_t seed = 0;
  std::uint64_t policy_hash = 0;  ///< digest of the policy parameters (RunConfig::policy_hash)
  RunResult result = RunResult::completed;
  core::Tick end_tick = 0;
  core::Tick failure_tick = -1;  ///< -1 unless the run failed
  std::string cause;             ///< why it failed, empty when completed
  std::uint32_t arrivals = 0;
  std::uint32_t exited = 0;
  std::uint32_t exited_in_window = 0;
  std::uint32_t failed_inspections = 0;
  std::uint32_t waited_outside = 0;                           ///< arrivals that found the entrance occupied
  double throughput_window = 0.0;                             ///< exits in the 5-hour window per hour
  double throughput_drain = 0.0;                              ///< exits per hour from first arrival to last exit
  double mean_time_in_yard_s = 0.0;                           ///< over exited vehicles, arrival to exit
  double distance_m = 0.0;                                    ///< driven by all vehicles
  std::array<double, core::kStationKindCount> utilization{};  ///< busy bay share by kind
  /// The task kind with the lowest bound (capacity over Table I's mean task time), and the
  /// share of its bay-ticks spent on a task from the first tick all its bays were taken to
  /// the last tick a task started there; negative when its bays were never all taken.
  core::StationKind bottleneck = core::StationKind::charging;
  double bottleneck_utilization = -1.0;
  std::uint32_t collisions = 0;  ///< shared road cells and swaps
  std::uint32_t capacity_violations = 0;
  std::uint32_t illegal_moves = 0;
  std::uint64_t replans = 0;  ///< ticks on which the plan was recomputed
  /// Ticks that stalled until the world sent their events again (a sample lost below the
  /// Bus; see transport::DriveOptions::resend). Runs in processes only.
  std::uint64_t stalled_ticks = 0;
  /// Paced runs: ticks whose events the world sent again to a host left behind on them
  /// (World::resend_to_hosts_behind).
  std::uint64_t behind_resends = 0;
  /// Paced runs: vehicle-ticks listed as stale (a vehicle whose state of k-1 had not reached
  /// the world when tick k opened, planned around by everyone; docs/design.md, section 5). 0 in lockstep.
  std::uint64_t stale_vehicle_ticks = 0;
  /// Paced runs: vehicles declared stopped because their agent fell silent, and how many of
  /// those were heard from again (a restarted host recovered them). See World::stop_silent.
  std::uint32_t stopped_vehicles = 0;
  std::uint32_t recovered_vehicles = 0;
  /// Paced runs: station-ticks listed as stale (a station whose status of k-1 had not reached
  /// the world when tick k opened: it admitted nobody new in k), stations declared stopped
  /// (their host fell silent) and stopped stations heard from again.
  std::uint64_t stale_station_ticks = 0;
  std::uint32_t stopped_stations = 0;
  std::uint32_t recovered_stations = 0;
  /// What happened to them, one line per event ("tick 812: vehicles 18-35 stopped ...").
  std::vector<std::string> incidents;
  /// Injected faults (--drop ...) on the participants of this process: samples received,
  /// and how many of them were dropped, duplicated, reordered, delayed.
  transport::FaultCounts faults;
  /// Received samples that failed validation and were dropped, by reason: at the world and,
  /// for a run in one process, at every participant.
  transport::RejectionCounts rejected;
  double tick_p50_ms = 0.0;  ///< wall time of one lockstep tick at the world (runs in processes)
  /// Runs in processes: seconds from the world's start until every participant had joined and
  /// matched every other (discovery), 0 in one process.
  double join_s = 0.0;
  /// Open roster (vehicle hosts join during the run): the hosts that announced themselves in
  /// all, and the seconds the world waited, ticks not counted, for the host of a vehicle
  /// about to arrive.
  bool open_roster = false;
  std::uint32_t hosts_joined = 0;
  double roster_wait_s = 0.0;
  double tick_p99_ms = 0.0;
  double state_bytes_per_vehicle_tick = 0.0;  ///< VehicleState payload, estimated from the XCDR1 layout
};

nlohmann::ordered_json to_json(const RunSummary& summary);
void print_text(std::ostream& out, const RunSummary& summary);

}  // namespace yard::sim
