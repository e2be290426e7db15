#pragma once
/// Receive side of the lockstep tick protocol (DESIGN §5): buffers what a Bus delivers by
/// tick, so that a participant deciding tick k reads exactly the states of k-1 and the
/// events of k, whatever order they arrived in. Not thread-safe; one per participant.

#include <map>
#include <optional>
#include <vector>

#include "yard/core/snapshot.hpp"
#include "yard/transport/bus.hpp"

namespace yard::transport {

class LockstepInbox {
 public:
  explicit LockstepInbox(Bus& bus) : bus_(bus) {}

  /// Takes everything the bus holds.
  void poll();
  [[nodiscard]] std::optional<core::TickMessage> tick(core::Tick k) const;
  [[nodiscard]] const std::vector<core::RunConfig>& run_configs() const { return run_configs_; }
  /// True when Tick k and all the events it announces are here.
  [[nodiscard]] bool has_events_of(core::Tick k) const;
  /// States of tick t received so far (sorted by vehicle id, one per vehicle, newest kept).
  [[nodiscard]] std::vector<core::VehicleState> vehicle_states(core::Tick t) const;
  [[nodiscard]] std::vector<core::StationStatus> station_statuses(core::Tick t) const;
  /// The canonical snapshot for deciding tick k: states of k-1 and events of k.
  [[nodiscard]] core::Snapshot snapshot(const core::Yard& yard, core::Tick k) const;
  /// Drops everything older than tick k-1.
  void forget_before(core::Tick k);

 private:
  Bus& bus_;
  std::vector<core::RunConfig> run_configs_;
  std::map<core::Tick, core::TickMessage> ticks_;
  std::map<core::Tick, std::vector<core::Arrival>> arrivals_;
  std::map<core::Tick, std::vector<core::TaskCompletion>> completions_;
  std::map<core::Tick, std::vector<core::InspectionFailure>> failures_;
  std::map<core::Tick, std::map<core::VehicleId, core::VehicleState>> vehicles_;
  std::map<core::Tick, std::map<core::StationId, core::StationStatus>> stations_;
};

}  // namespace yard::transport
