#pragma once
/// The history of one run as yard-view shows it: every vehicle's changes of cell, status and
/// station by tick (the trace's vehicle lines), from a trace file or a live run, and the state
/// of the yard at any tick reached so far. Thread-safe: one writer (the trace reader or the
/// live feed) and any number of readers (the HTTP server's and the terminal's threads).

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/yard.hpp"

namespace yard::view {

/// What the trace header says of the run besides the yard.
struct RunInfo {
  std::uint64_t seed = 0;
  std::string policy;
  std::uint32_t demand = 0;
  double tick_seconds = core::kTickSeconds;  ///< seconds of yard time per tick
};

/// One vehicle line of the trace: from tick `t` on the vehicle is here, until its next change.
struct VehicleChange {
  core::Tick t = 0;
  core::Cell cell = core::kOffRoad;  ///< kOffRoad: the trace's null (outside, exited)
  core::VehicleStatus status = core::VehicleStatus::waiting_outside;
  core::StationId station = core::kNoStation;  ///< kNoStation: the trace's null
};

/// How the run ended, or how it failed before its end (the trace's end line).
struct RunOutcome {
  std::string result;                 ///< "completed", "facility_failure" or "gridlock"
  std::optional<core::Tick> failure;  ///< the tick of the failure
  std::string cause;                  ///< who and why, in the world's words; empty when completed
};

/// One vehicle as the view draws it at a tick.
struct VehicleView {
  core::VehicleId vehicle = 0;
  VehicleChange now;
  std::vector<core::Cell> path;  ///< the plan it broadcast (live, newest tick only), else empty
};

struct StationView {
  core::StationId station = 0;
  std::vector<core::VehicleId> occupants;  ///< vehicles in its bays, ascending
};

/// The yard at tick `t`.
struct YardState {
  core::Tick t = 0;
  std::vector<VehicleView> vehicles;  ///< every vehicle that has arrived by t, by id
  std::vector<StationView> stations;  ///< every station, by id
  std::uint32_t arrivals = 0;         ///< vehicles whose first line is at or before t
  std::uint32_t exited = 0;
  /// Exits per hour of yard time from tick 0 to t (0 at t = 0).
  double throughput_per_hour = 0.0;
  /// Set from the failure's tick on: what failed and the cells where it did (the stranded
  /// vehicle, or every vehicle standing on the road in a gridlock).
  std::optional<RunOutcome> failure;
  std::vector<core::Cell> failure_cells;
};

class Timeline {
 public:
  Timeline(core::Yard yard, RunInfo info);

  /// Immutable after construction: safe to use from any thread without the lock.
  [[nodiscard]] const core::Yard& yard() const { return yard_; }
  [[nodiscard]] const RunInfo& info() const { return info_; }

  /// Appends a change of `vehicle`. Changes of one vehicle come in tick order; one that does
  /// not (a sample older than the vehicle's last) is ignored and false returned. A change that
  /// repeats the vehicle's cell, status and station is not stored.
  bool record(core::VehicleId vehicle, const VehicleChange& change);
  /// The paths the vehicles broadcast at tick `t` (live runs): replaces the previous tick's.
  void set_paths(core::Tick t, std::map<core::VehicleId, std::vector<core::Cell>> paths);
  /// Every tick up to `t` holds all its changes: the newest tick a reader may ask for. The
  /// first call also sets the oldest (a live view may join a run under way; a trace starts at 0).
  void reached(core::Tick t);
  /// The run is over at tick `t` with `outcome` (the trace's end line, or the live run's last
  /// tick). A failure's tick must be at or before `t`.
  void finish(core::Tick t, RunOutcome outcome);

  /// The newest complete tick, -1 before the first.
  [[nodiscard]] core::Tick newest() const;
  /// The oldest tick held, -1 before the first.
  [[nodiscard]] core::Tick first() const;
  /// The last tick and the outcome, once the run is over.
  [[nodiscard]] std::optional<std::pair<core::Tick, RunOutcome>> outcome() const;
  /// The yard at tick `t`, first() <= t <= newest(). Throws std::out_of_range otherwise.
  [[nodiscard]] YardState state_at(core::Tick t) const;
  /// Vehicles seen so far.
  [[nodiscard]] std::size_t vehicle_count() const;

 private:
  [[nodiscard]] YardState state_locked(core::Tick t) const;
  [[nodiscard]] std::vector<core::Cell> failure_cells(const YardState& at_failure) const;

  const core::Yard yard_;
  const RunInfo info_;
  mutable std::mutex mutex_;
  std::vector<std::vector<VehicleChange>> changes_;  // by vehicle id; empty: never seen
  std::map<core::VehicleId, std::vector<core::Cell>> paths_;
  core::Tick paths_tick_ = -1;
  core::Tick first_ = -1;
  core::Tick newest_ = -1;
  std::optional<std::pair<core::Tick, RunOutcome>> outcome_;
  std::vector<int> bay_station_;  // by cell index: the station whose bay it is, -1 for none
};

}  // namespace yard::view
