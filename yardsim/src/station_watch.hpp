#pragma once
/// The world's view of the station agents in a paced run: which of them were heard from in
/// time for each tick, the status everyone last agreed on for each, and which are stopped
/// (their host is gone). Internal to yard::sim. Not thread-safe.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "yard/core/messages.hpp"

namespace yard::sim {

class StationWatch {
 public:
  /// A station stale for `stop_after_ticks` ticks in a row is declared stopped; 0: never.
  StationWatch(const core::Yard& yard, core::Tick stop_after_ticks);

  /// A status that passed validation.
  void take(const core::StationStatus& status);

  /// What opening tick k means for the stations.
  struct Opened {
    std::vector<core::StationId> stale;  ///< no status of k-1 in time, ascending
    /// Newly stopped: their agreed status, stamped k-1, to publish (with the run id).
    std::vector<core::StationStatus> held;
    std::vector<std::string> incidents;  ///< stopped or heard from again, in words
    std::uint32_t stopped = 0;
    std::uint32_t recovered = 0;
  };
  /// Tick k opens now: a station whose status of k-1 is here is agreed on from it, one whose
  /// status is missing is stale in Tick k, and everyone keeps using its last agreed status.
  Opened open_tick(core::Tick k);
  /// True while some station is declared stopped (its host silent).
  [[nodiscard]] bool any_stopped() const;

 private:
  struct Station {
    core::StationStatus agreed;  // the status of k-1 at the last tick k it was not stale
    core::Tick stale_since = -1;
    bool stopped = false;
  };
  const core::Yard& yard_;
  core::Tick stop_after_ticks_;
  std::vector<Station> stations_;
  std::map<core::Tick, std::map<core::StationId, core::StationStatus>> received_;
};

}  // namespace yard::sim
