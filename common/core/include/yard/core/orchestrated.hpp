#pragma once
/// The orchestrated policy (the paper's framework): every vehicle computes the same joint
/// plan - priorities, assignments, paths - from the same snapshot. plan_tick is a pure
/// function of its inputs.

#include <cstdint>
#include <vector>

#include "yard/core/priority.hpp"
#include "yard/core/snapshot.hpp"

namespace yard::core {

struct PlannerScratch;

/// Extra limits on the adaptive policy's gate, from a policy file: the head of the queue
/// outside enters only while both hold. They can only keep vehicles outside longer, so the
/// policy's guarantees stand whatever their values. 0 turns a limit off.
struct AdmissionLimits {
  std::uint32_t max_in_yard = 0;      ///< vehicles on the road or in a station, at most
  std::uint32_t parking_reserve = 0;  ///< parking bays that must stay free after an entry
  friend bool operator==(const AdmissionLimits&, const AdmissionLimits&) = default;
};

struct OrchestratedConfig {
  PriorityWeights weights;
  Tick horizon = 250;    ///< ticks a path may look ahead; below kMaxPathLength
  Tick wait_slack = 64;  ///< ticks of waiting a path may add to its free-road time
  /// Gate metering (policy orchestrated-metered): the head of the outside queue enters only
  /// when a task station has room for it and, after it, parking would still have a free bay
  /// for every vehicle in the yard that has tasks left and is not parked; else it waits
  /// outside. So a vehicle finishing a task can always fall back on parking.
  bool meter_entrance = false;
  /// The run's model (RunConfig::model). Under Model::paper, stations are assigned by steps
  /// 1-4 read literally (assign_stations_literally), and paths are reserved first for the
  /// vehicle on the entrance cell and the head of the queue outside, so that circulating
  /// traffic yields to arrivals.
  Model model = Model::yardmesh;
  AdmissionLimits admission;  ///< policy adaptive only
  /// Tick at which the run's arrival window ends (RunConfig::window_ticks), policy adaptive
  /// only: until then its bottleneck serves first the vehicles that can still leave within
  /// the window. Comes with the run, so it is not a policy parameter.
  Tick peak_end = kWindowTicks;
};

/// Digest of the parameters a policy file sets (weights, horizon, wait slack, admission
/// limits that are on; not meter_entrance or model, which the policy and RunConfig decide): every planner of a
/// run must use the same. Limits that are off leave the digest as it was before they existed.
std::uint64_t parameters_hash(const OrchestratedConfig& config);

struct TickPlan {
  std::uint64_t snapshot_hash = 0;
  bool replanned = false;
  std::vector<VehicleState> next;  ///< state at snapshot.tick of every vehicle present, by id
  std::size_t expansions = 0;      ///< A* nodes expanded (for benchmarks)
  std::size_t planned = 0;         ///< vehicles given a new path
};

/// Decides tick snapshot.tick for every vehicle. Re-plans (assignment of steps 1-4 and
/// prioritized Space-Time A*) when an event happened, a vehicle left a station or entered the
/// yard, or a plan is blocked; otherwise every vehicle follows the path it broadcast.
/// `scratch` is the planner's memory, prepared here for this yard; the overload without it
/// uses the calling thread's (thread_scratch).
TickPlan plan_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot,
                   PlannerScratch& scratch);
TickPlan plan_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot);

}  // namespace yard::core
