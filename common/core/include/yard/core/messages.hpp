#pragma once
/// Domain messages: the only things agents, stations and the world exchange. Each mirrors
/// one topic of idl/yard.idl (docs/design.md, section 5); transport backends convert them to and from their
/// vendor's generated types. Plain values: copy freely, no thread-safety concerns.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "yard/core/cell.hpp"
#include "yard/core/units.hpp"
#include "yard/core/yard.hpp"

namespace yard::core {

using VehicleId = std::uint32_t;

/// Longest planned path a VehicleState may carry (the IDL bound of the sequence).
inline constexpr std::size_t kMaxPathLength = 256;
/// Most vehicle ids a Tick's stale list may carry (the IDL bound MAX_VEHICLES).
inline constexpr std::size_t kMaxStaleVehicles = 4096;

enum class VehicleStatus : std::uint8_t {
  waiting_outside = 0,
  driving = 1,
  at_gate = 2,
  in_station = 3,
  parked = 4,
  exited = 5,
  failed_inspection = 6,
  stranded = 7,
};
const char* to_string(VehicleStatus status);

enum class PolicyKind : std::uint8_t {
  isolated = 0,      ///< the paper's baseline
  orchestrated = 1,  ///< the paper's framework
  /// Beyond the paper: orchestrated, and the head of the queue outside enters only when a
  /// task station has room for it, so that parking stays the buffer of vehicles already in.
  orchestrated_metered = 2,
  /// Beyond the paper: tasks in a fixed order, a vehicle leaves its place only with the next
  /// one counted for it and a complete path there (yard/core/adaptive.hpp). Never strands.
  adaptive = 3,
};
const char* to_string(PolicyKind policy);
std::optional<PolicyKind> policy_from_string(const std::string& name);

/// How the yard itself behaves where the paper leaves a choice (docs/model.md, "The two
/// models"). Every participant of a run follows the model its RunConfig names.
enum class Model : std::uint8_t {
  /// The default: vehicles entering from outside yield to circulating traffic.
  yardmesh = 0,
  /// The paper read literally: arrivals enter at their arrival tick whenever the entrance
  /// cell is free, and circulating traffic yields to them. Defined for the paper's two
  /// policies, isolated and orchestrated.
  paper = 1,
};
const char* to_string(Model model);
std::optional<Model> model_from_string(const std::string& name);
/// True if `policy` is defined under `model` (paper: isolated and orchestrated only).
bool model_defines(Model model, PolicyKind policy);

/// Published by yardsim: vehicle `vehicle` arrives outside the entrance at `tick`.
/// The world draws every random attribute so that agents never draw anything themselves.
struct Arrival {
  VehicleId vehicle = 0;
  Tick tick = 0;
  Tick charge_need = 0;          ///< ticks of charging to reach 100 %
  std::int32_t trust_micro = 0;  ///< trust score in millionths, uniform in [0, 10'000'000]
  std::uint64_t run_id = 0;      ///< RunConfig::run_id of the run it belongs to
  friend bool operator==(const Arrival&, const Arrival&) = default;
};

/// Published by yardsim: the task (or parking dwell) of `vehicle` at `station` ends at `tick`.
struct TaskCompletion {
  VehicleId vehicle = 0;
  StationId station = kNoStation;
  Tick tick = 0;
  std::uint64_t run_id = 0;  ///< RunConfig::run_id of the run it belongs to
  friend bool operator==(const TaskCompletion&, const TaskCompletion&) = default;
};

/// Published by yardsim together with the inspection's TaskCompletion: the vehicle failed.
struct InspectionFailure {
  VehicleId vehicle = 0;
  StationId station = kNoStation;
  Tick tick = 0;
  std::uint64_t run_id = 0;  ///< RunConfig::run_id of the run it belongs to
  friend bool operator==(const InspectionFailure&, const InspectionFailure&) = default;
};

/// Published by yardsim to open lockstep tick `tick`, after the events of that tick. The
/// counts let a receiver know when it holds every event of the tick.
struct TickMessage {
  Tick tick = 0;
  std::uint32_t arrivals = 0;
  std::uint32_t completions = 0;
  std::uint32_t failures = 0;
  std::uint32_t vehicles_expected = 0;  ///< vehicle states that tick-1 carried
  bool final_tick = false;              ///< the run is over; participants stop after this
  std::uint64_t run_id = 0;             ///< RunConfig::run_id of the run it belongs to
  /// Paced runs only (empty in lockstep): vehicles whose state of tick-1 had not reached the
  /// world when it opened this tick, ascending. Their states of tick-1 are not used by
  /// anyone; every participant plans around where they could be instead (the stale-peer
  /// rule, docs/design.md, section 5), and each of them holds still for this tick.
  std::vector<VehicleId> stale;
  /// Paced runs only: stations whose status of tick-1 had not reached the world when it
  /// opened this tick, ascending. Everyone deciding this tick uses the station's last agreed
  /// status instead, so that it admits nobody new until it is heard from again.
  std::vector<StationId> stale_stations;
  friend bool operator==(const TickMessage&, const TickMessage&) = default;
};

/// Published by every vehicle every tick (key: vehicle).
struct VehicleState {
  VehicleId vehicle = 0;
  Tick tick = 0;
  Cell cell = kOffRoad;  ///< road cell, or the bay's cell while in a station; off-road outside
  VehicleStatus status = VehicleStatus::waiting_outside;
  StationId station = kNoStation;  ///< station whose gate or bay the vehicle occupies
  std::int16_t bay = -1;           ///< bay index within `station` while inside
  TaskMask remaining = kAllTasks;  ///< tasks still to do
  std::uint8_t completed = 0;      ///< tasks done
  Tick charge_remaining = 0;       ///< ticks of charging still needed
  Tick entry_tick = 0;             ///< tick of arrival
  std::int32_t trust_micro = 0;
  Tick status_since = 0;   ///< tick at which status, cell kind or station last changed
  bool task_done = false;  ///< in a station whose task (or dwell) has ended
  bool failed_inspection = false;
  StationId assignment = kNoStation;     ///< target station, kToExit, or none
  StationId entry_request = kNoStation;  ///< station asked to admit this vehicle
  Tick request_since = 0;                ///< tick the current entry request was first made
  std::uint64_t tried_stations = 0;      ///< isolated: stations found full on this lap (bit = id)
  std::vector<Cell> path;                ///< planned cells from tick+1 on; kOffRoad = inside/outside
  bool plan_blocked = false;             ///< the plan does not reach its goal yet: re-plan next tick
  std::int64_t priority_micro = 0;       ///< priority score (1) in millionths of a point
  std::uint64_t plan_hash = 0;           ///< hash of the snapshot the plan came from
  std::uint64_t run_id = 0;              ///< RunConfig::run_id of the run it belongs to
  friend bool operator==(const VehicleState&, const VehicleState&) = default;
};

struct Occupant {
  VehicleId vehicle = 0;
  std::int16_t bay = 0;
  friend bool operator==(const Occupant&, const Occupant&) = default;
};

/// Published by every station every tick (key: station).
struct StationStatus {
  StationId station = kNoStation;
  Tick tick = 0;
  std::uint16_t capacity = 0;
  std::vector<Occupant> occupants;  ///< vehicles inside, by vehicle id
  std::vector<Occupant> admitted;   ///< vehicles at or approaching the gate that may enter
  std::uint64_t run_id = 0;         ///< RunConfig::run_id of the run it belongs to
  friend bool operator==(const StationStatus&, const StationStatus&) = default;
};

enum class ParticipantRole : std::uint8_t { world = 0, stations = 1, vehicles = 2 };

/// Published by every station and vehicle-agent host (key: name) when it joins (tick -1) and
/// after it has decided each tick, so that the world paces the lockstep by every host - also
/// one whose vehicles have not arrived yet - and can name a host that is missing.
/// (docs/protocol.md, "ParticipantStatus".)
struct ParticipantStatus {
  std::string name;  ///< unique per host, e.g. "vehicles 0-31", "stations"
  ParticipantRole role = ParticipantRole::vehicles;
  VehicleId first_vehicle = 0;  ///< vehicles hosts: the ids served
  VehicleId last_vehicle = 0;
  Tick tick = -1;  ///< last tick decided; -1 on joining
  std::uint64_t run_id = 0;
  /// Discovery as this host sees it: the least, over the topics it writes, of readers matched
  /// to its writers, and the least, over every topic, of writers matched to its readers (its
  /// own included). Every participant reads every topic, so the world starts tick 0 only when
  /// each host's writers have matched every participant and each of its readers some writer.
  std::uint32_t matched_readers = 0;
  std::uint32_t matched_writers = 0;
  friend bool operator==(const ParticipantStatus&, const ParticipantStatus&) = default;
};

/// Published once by yardsim, transient-local, so that late or mismatched participants can
/// refuse to start.
struct RunConfig {
  std::uint64_t run_id = 0;
  std::string yard_name;
  std::uint64_t yard_hash = 0;
  std::uint64_t seed = 0;
  PolicyKind policy = PolicyKind::orchestrated;
  std::uint32_t demand = 0;
  Tick window_ticks = kWindowTicks;
  std::uint32_t vehicle_capacity = 0;  ///< ids 0..vehicle_capacity-1 may arrive
  /// Ticks open on the clock (yardsim run --pace), so a participant that falls behind may
  /// receive its peers' samples of ticks it has not seen opened yet (MessageValidator).
  bool paced = false;
  /// Digest of the policy parameters every planner of the run uses (core::parameters_hash):
  /// a process started with other parameters refuses to join.
  std::uint64_t policy_hash = 0;
  Model model = Model::yardmesh;
  /// Vehicle agents join during the run (one process per vehicle, started before its arrival
  /// and gone after it left): nobody waits at tick 0 for a claim on every vehicle id, and
  /// yardsim opens a tick with an arrival only once a host serving that vehicle has decided the
  /// tick before. Lockstep runs only.
  bool open_roster = false;
  friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

}  // namespace yard::core
