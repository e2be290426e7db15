#pragma once
/// The trace (docs/design.md, section 6, docs/trace-format.md): JSON lines that outside tools check.
/// Writes to a stream the caller owns; not thread-safe.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "yard/core/messages.hpp"
#include "yard/sim/summary.hpp"

namespace yard::sim {

/// The yard as the trace header carries it: name, map, entrance, exit and every station with
/// its kind, capacity, gate, exit and bays (docs/trace-format.md).
nlohmann::ordered_json yard_json(const core::Yard& yard);

/// The cause a facility failure names for a vehicle that is `stranded` in `state`.
std::string stranded_cause(const core::Yard& yard, const core::VehicleState& state);
/// The cause of a gridlock on the road: nobody on it moved for `ticks`.
std::string road_gridlock_cause(core::Tick ticks);
/// The cause of a gridlock in the drain: nobody left the yard for `ticks` after the window.
std::string drain_gridlock_cause(core::Tick ticks);

class TraceWriter {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  void header(const core::Yard& yard, std::uint64_t seed, core::PolicyKind policy, core::Model model,
              std::uint32_t demand);
  void vehicle(const core::Yard& yard, core::Tick t, const core::VehicleState& state);
  void task(const core::Yard& yard, core::Tick t, core::VehicleId vehicle, core::StationId station, bool start);
  void end(const RunSummary& summary);

 private:
  std::ostream& out_;
};

}  // namespace yard::sim
