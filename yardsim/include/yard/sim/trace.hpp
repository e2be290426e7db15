#pragma once
/// The trace (docs/design.md, section 6, docs/trace-format.md): JSON lines that outside tools check.
/// Writes to a stream the caller owns; not thread-safe.

#include <ostream>

#include "yard/core/messages.hpp"
#include "yard/sim/summary.hpp"

namespace yard::sim {

class TraceWriter {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  void header(const core::Yard& yard, std::uint64_t seed, core::PolicyKind policy, std::uint32_t demand);
  void vehicle(const core::Yard& yard, core::Tick t, const core::VehicleState& state);
  void task(const core::Yard& yard, core::Tick t, core::VehicleId vehicle, core::StationId station, bool start);
  void end(const RunSummary& summary);

 private:
  std::ostream& out_;
};

}  // namespace yard::sim
