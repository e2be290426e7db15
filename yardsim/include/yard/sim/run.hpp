#pragma once
/// One five-hour scenario with every participant in this process: the world, the station
/// agents and the vehicle agents, each on its own participant of an in-memory Bus, under the
/// lockstep tick protocol. Thread-safe to call from several threads at once.

#include <cstdint>
#include <optional>
#include <ostream>

#include "yard/core/orchestrated.hpp"
#include "yard/sim/summary.hpp"
#include "yard/sim/world.hpp"

namespace yard::sim {

struct RunOptions {
  WorldConfig world;
  core::OrchestratedConfig orchestrated;
  std::ostream* trace = nullptr;              ///< JSON-lines trace, if wanted
  std::optional<std::uint64_t> shuffle_seed;  ///< deliver each batch in a shuffled order
  bool share_plans = true;                    ///< agents share one plan evaluation per tick
};

RunSummary run_in_process(const core::Yard& yard, const RunOptions& options);

}  // namespace yard::sim
