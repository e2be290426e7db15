#include "world_metrics.hpp"

#include "yard/core/station_rules.hpp"

namespace yard::sim {

WorldMetrics::WorldMetrics(const core::Yard& yard, core::StationKind bottleneck)
    : yard_(yard), bottleneck_(bottleneck) {}

void WorldMetrics::arrived(core::Tick k) {
  if (first_arrival_ < 0) first_arrival_ = k;
}

void WorldMetrics::exited(core::Tick k, core::Tick arrival) {
  time_in_yard_ticks_ += static_cast<double>(k - arrival);
  last_exit_ = k;
}

void WorldMetrics::tick(core::Tick k, const std::vector<core::VehicleState>& states,
                        const std::vector<const core::VehicleState*>& previous, const std::vector<int>& inside) {
  // Estimated XCDR1 payload of yard::VehicleState from its field layout: about 80 bytes of
  // fixed fields with alignment (56 before the path, 24 after), 4 bytes a path cell; RTPS
  // headers come on top. An estimate for sizing, not a measurement of the wire.
  for (const auto& s : states) state_bytes_ += 80.0 + 4.0 * static_cast<double>(s.path.size());
  state_samples_ += static_cast<double>(states.size());
  measure_bottleneck(k, states, previous);
  for (std::size_t i = 0; i < inside.size(); ++i) {
    busy_bay_ticks_[static_cast<std::size_t>(yard_.station(static_cast<core::StationId>(i)).kind)] += inside[i];
  }
  ++measured_ticks_;
}

void WorldMetrics::measure_bottleneck(core::Tick k, const std::vector<core::VehicleState>& states,
                                      const std::vector<const core::VehicleState*>& previous) {
  auto in_bottleneck = [&](const core::VehicleState& v) {
    return core::is_inside(v) && v.station < yard_.stations().size() && yard_.station(v.station).kind == bottleneck_;
  };
  int taken = 0;
  int working = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& s = states[i];
    if (!in_bottleneck(s)) continue;
    ++taken;
    if (!s.task_done) ++working;
    const core::VehicleState* before = previous[i];
    if (before == nullptr || !in_bottleneck(*before) || before->station != s.station) bottleneck_last_start_ = k;
  }
  if (bottleneck_full_since_ < 0 && taken >= yard_.capacity_of(bottleneck_)) bottleneck_full_since_ = k;
  if (bottleneck_full_since_ >= 0) bottleneck_working_.push_back(working);
}

void WorldMetrics::finish(RunSummary& summary, core::Tick window_ticks) const {
  const double window_hours = core::seconds_from_ticks(window_ticks) / 3600.0;
  summary.throughput_window = static_cast<double>(summary.exited_in_window) / window_hours;
  if (summary.exited > 0 && last_exit_ > first_arrival_) {
    summary.throughput_drain =
        static_cast<double>(summary.exited) / (core::seconds_from_ticks(last_exit_ - first_arrival_) / 3600.0);
    summary.mean_time_in_yard_s = core::seconds_from_ticks(1) * time_in_yard_ticks_ / summary.exited;
  }
  for (int kind = 0; kind < core::kStationKindCount; ++kind) {
    const int capacity = yard_.capacity_of(static_cast<core::StationKind>(kind));
    if (capacity > 0 && measured_ticks_ > 0) {
      summary.utilization[static_cast<std::size_t>(kind)] =
          busy_bay_ticks_[static_cast<std::size_t>(kind)] / (static_cast<double>(capacity) * measured_ticks_);
    }
  }
  if (bottleneck_full_since_ >= 0 && bottleneck_last_start_ >= bottleneck_full_since_) {
    const auto ticks = static_cast<std::size_t>(bottleneck_last_start_ - bottleneck_full_since_ + 1);
    double working = 0.0;
    for (std::size_t t = 0; t < ticks && t < bottleneck_working_.size(); ++t) working += bottleneck_working_[t];
    summary.bottleneck_utilization =
        working / (static_cast<double>(yard_.capacity_of(bottleneck_)) * static_cast<double>(ticks));
  }
  if (state_samples_ > 0) summary.state_bytes_per_vehicle_tick = state_bytes_ / state_samples_;
}

}  // namespace yard::sim
