#pragma once
/// Receive side of the lockstep tick protocol (DESIGN §5): buffers what a Bus delivers by
/// tick, so that a participant deciding tick k reads exactly the states of k-1 and the
/// events of k, whatever order they arrived in. Not thread-safe; one per participant.

#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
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
  [[nodiscard]] std::size_t vehicle_state_count(core::Tick t) const;
  [[nodiscard]] std::size_t station_status_count(core::Tick t) const;
  /// True when everything deciding tick k needs is here: Tick k with all its events, the
  /// `vehicles_expected` vehicle states of k-1 and, if `stations` > 0, that many statuses.
  [[nodiscard]] bool ready_for(core::Tick k, std::size_t stations) const;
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

/// Calls step(k) for k = 0, 1, ... (each until it returns true) until finished(); waits on
/// `bus` between tries. Throws std::runtime_error when tick k has not come for `idle`.
template <typename Step, typename Finished>
void drive_ticks(Bus& bus, Step step, Finished finished, std::chrono::milliseconds idle) {
  core::Tick k = 0;
  auto deadline = std::chrono::steady_clock::now() + idle;
  while (!finished()) {
    if (step(k)) {
      ++k;
      deadline = std::chrono::steady_clock::now() + idle;
      continue;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("tick " + std::to_string(k) + " did not come (or not all of its samples) within " +
                               std::to_string(idle.count() / 1000) + " s: is yardsim still running?");
    }
    bus.wait(std::chrono::milliseconds(5));
  }
}

/// Blocks until the run's RunConfig (transient-local) arrives on `bus`; throws
/// std::runtime_error after `timeout`, naming the domain's silence.
core::RunConfig await_run_config(Bus& bus, std::chrono::milliseconds timeout);

/// What differs between the published run and this process's own settings, empty if they
/// match. `policy` and `seed` are checked only when given.
std::string run_mismatch(const core::RunConfig& run, const core::Yard& yard, std::optional<core::PolicyKind> policy,
                         std::optional<std::uint64_t> seed);

}  // namespace yard::transport
