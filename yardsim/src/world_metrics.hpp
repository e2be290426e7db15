#pragma once
// What the world measures of a run, besides the referee's counts: time in yard, throughput,
// each station kind's utilization, the bottleneck's utilization, the state payload. Fed
// tick by tick in order by World; not thread-safe.

#include <array>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/sim/summary.hpp"

namespace yard::sim {

class WorldMetrics {
 public:
  /// `yard` must outlive the metrics.
  WorldMetrics(const core::Yard& yard, core::StationKind bottleneck);

  void arrived(core::Tick k);
  /// A vehicle that arrived at `arrival` left the yard at k.
  void exited(core::Tick k, core::Tick arrival);
  /// Tick k's states, with each one's state of the tick before (null for a new vehicle), and
  /// how many vehicles were inside each station.
  void tick(core::Tick k, const std::vector<core::VehicleState>& states,
            const std::vector<const core::VehicleState*>& previous, const std::vector<int>& inside);
  /// The last tick a vehicle left the yard; -1 before the first.
  [[nodiscard]] core::Tick last_exit() const { return last_exit_; }
  /// Fills throughput, time in yard, utilizations and payload of `summary`, whose exit
  /// counts are complete.
  void finish(RunSummary& summary, core::Tick window_ticks) const;

 private:
  void measure_bottleneck(core::Tick k, const std::vector<core::VehicleState>& states,
                          const std::vector<const core::VehicleState*>& previous);

  const core::Yard& yard_;
  const core::StationKind bottleneck_;
  core::Tick first_arrival_ = -1;
  core::Tick last_exit_ = -1;
  double time_in_yard_ticks_ = 0.0;
  std::array<double, core::kStationKindCount> busy_bay_ticks_{};
  core::Tick measured_ticks_ = 0;
  double state_bytes_ = 0.0;
  double state_samples_ = 0.0;
  /// The bottleneck's bays at work on each tick from the first tick all were taken, and the
  /// last tick a task started there (RunSummary::bottleneck_utilization).
  std::vector<int> bottleneck_working_;
  core::Tick bottleneck_full_since_ = -1;
  core::Tick bottleneck_last_start_ = -1;
};

}  // namespace yard::sim
