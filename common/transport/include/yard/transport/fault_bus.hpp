#pragma once
/// Fault injection above any Bus backend: what a participant receives is dropped, delivered
/// twice, held back behind later samples, or delayed by ticks, each at a seeded rate. Faults
/// act on the receiving side, as loss on a real network does: every participant loses its
/// own samples independently. Not thread-safe, like the Bus it wraps.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "yard/core/messages.hpp"
#include "yard/transport/bus.hpp"

namespace yard::transport {

/// Topic names as on the wire: RunConfig, Tick, Arrival, TaskCompletion, InspectionFailure,
/// VehicleState, StationStatus, ParticipantStatus.
struct FaultPlan {
  double drop = 0.0;                            ///< share of received samples dropped, on every topic [0, 1)
  std::map<std::string, double> drop_by_topic;  ///< overrides `drop` for a topic [0, 1)
  double duplicate = 0.0;                       ///< share delivered twice [0, 1]
  double reorder = 0.0;                         ///< share held back until after the next samples [0, 1]
  double delay_share = 0.0;                     ///< share delayed by `delay_ticks` [0, 1]
  int delay_ticks = 0;                          ///< a delayed sample waits until this many more Ticks were seen
  /// From the first Tick at or after this one seen (>= 0), no VehicleState arrives until the
  /// participant renews its readers (Bus::renew_readers), once: a reader whose stream stopped
  /// for good, which resends cannot repair. -1: none.
  core::Tick stall_states_at = -1;
  /// From the first Tick at or after this one seen (>= 0), nothing from the stations host
  /// arrives (no StationStatus, no ParticipantStatus of role stations) until the participant
  /// joins the domain again (Bus::rejoin), once: a participant whose own view of one peer
  /// broke for good, which neither resends nor new readers mend. -1: none.
  core::Tick cut_stations_at = -1;
  std::uint64_t seed = 1;  ///< with the participant's label, decides which samples

  [[nodiscard]] bool any() const;
  /// "drop 10% (VehicleState 30%), duplicate 5%, ..." for the log.
  [[nodiscard]] std::string describe() const;
};

/// Throws std::invalid_argument naming the field and the value for a rate out of range, a
/// negative delay, a delay share without ticks, or an unknown topic name.
void validate(const FaultPlan& plan);

/// Wraps `inner`. `label` names the participant ("world", "vehicles 0-39") so that each one
/// draws its own faults from the same seed.
std::unique_ptr<Bus> with_faults(std::unique_ptr<Bus> inner, FaultPlan plan, const std::string& label);

/// What a fault-injecting Bus did so far (for reports); zero for other buses.
struct FaultCounts {
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t delayed = 0;
};
FaultCounts fault_counts(const Bus& bus);

}  // namespace yard::transport
