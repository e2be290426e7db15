#pragma once
/// The adaptive policy: the orchestrated framework's shared plan (priorities, Space-Time A*)
/// with rules that keep a yard running at any demand and its bottleneck busy (docs/design.md,
/// "The adaptive policy", gives the argument):
///  - tasks in one order per yard (charging, inspection and cleaning loosest bound first,
///    loading last), so that a vehicle holding a bay waits only for a later kind, but for the
///    step below and a vehicle that failed inspection;
///  - the one step against the order: a free bay of the tightest kind (the order's third) may
///    be taken early, in all its bays but one and beyond that with a parking place kept for the
///    vehicle to step back to, so that the bottleneck starts with the first arrivals (such a
///    vehicle may wait in its bay for an earlier kind, and the bay left to the order keeps the
///    yard moving); when that kind is charging its bays go to
///    the vehicles that can still leave in the arrival window, shortest charge first, then
///    longest first, and after the window to the charges that let every charge still to
///    come end soonest (bay_schedule.hpp);
///  - a vehicle leaves its place (bay, parking, the queue outside) only with a place of its
///    next kind counted for it and a complete conflict-free path there, and otherwise stays
///    where it is, holding its bay; a vehicle on the road therefore always has somewhere to go;
///  - vehicles on the road keep the paths they committed to, which every later plan avoids,
///    so that none of them is ever blocked; a done vehicle whose next kind is full moves to
///    parking when someone waits for its bay;
///  - vehicles that wait in their places for each other in a circle move at once, each into
///    the place the next one leaves, when paths for all of them exist;
///  - when that kind is charging, whose ends are known ahead, a bay whose charge ends soon is
///    handed over: the occupant's way out from the tick after is committed first, and the
///    next vehicle sets off so as to arrive as the bay frees.
/// plan_adaptive_tick is a pure function of its inputs, like plan_tick.

#include <array>
#include <optional>

#include "yard/core/orchestrated.hpp"

namespace yard::core {

/// The order of an adaptive vehicle's tasks in `yard`: charging, inspection and cleaning by
/// their bound (capacity over mean task time, Table I), loosest first, ties by kind; then
/// loading, which the circuit puts last.
std::array<StationKind, 4> adaptive_task_order(const Yard& yard);

/// The first kind of `order` still in `remaining`; nullopt when no task is left.
std::optional<StationKind> next_task_kind(const std::array<StationKind, 4>& order, TaskMask remaining);

/// Decides tick snapshot.tick for every vehicle under the adaptive policy. Never strands a
/// vehicle: one that has nowhere to go stays in its bay, in parking or outside.
/// `scratch` is the planner's memory, prepared here for this yard; the overload without it
/// uses the calling thread's (thread_scratch).
TickPlan plan_adaptive_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot,
                            PlannerScratch& scratch);
TickPlan plan_adaptive_tick(const Yard& yard, const OrchestratedConfig& config, const Snapshot& snapshot);

}  // namespace yard::core
