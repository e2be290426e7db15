#pragma once
/// The isolated baseline: static rules, no plans, no priorities, no station status. A
/// vehicle drives the one-way loop towards the nearest needed station it has not found full
/// on this lap, asks at the gate, and enters or drives on; when every needed station was
/// full it heads for parking and retries after the dwell. It senses only the cells next to
/// it: it moves into a cell only if that cell was empty and no vehicle with right of way
/// could enter it too. Right of way goes by the side a vehicle comes from; under
/// Model::paper a vehicle leaving the entrance cell has it before everyone.

#include <vector>

#include "yard/core/snapshot.hpp"

namespace yard::core {

/// Everything the isolated rule reads from one snapshot, built once and shared by every
/// vehicle decided from that snapshot. Immutable after construction.
class IsolatedView {
 public:
  IsolatedView(const Yard& yard, const Snapshot& snapshot, Model model = Model::yardmesh);
  /// State of `vehicle` at snapshot.tick. Throws std::out_of_range if it is not present.
  [[nodiscard]] VehicleState decide(VehicleId vehicle) const;
  [[nodiscard]] const std::vector<VehicleState>& vehicles() const { return vehicles_; }

 private:
  [[nodiscard]] VehicleId on_cell(int index) const { return occupied_[static_cast<std::size_t>(index)]; }
  [[nodiscard]] bool may_enter(int cell, int from_cell, VehicleId self) const;
  [[nodiscard]] int rank_from(int cell, int from_cell) const;
  [[nodiscard]] StationId choose_target(const VehicleState& v, int from_cell) const;
  [[nodiscard]] int next_hop(int from_cell, StationId target) const;
  [[nodiscard]] VehicleState drive(VehicleState v) const;
  [[nodiscard]] VehicleState leave_station(const VehicleState& v) const;

  const Yard& yard_;
  const Snapshot& snapshot_;
  const Model model_;
  std::vector<VehicleState> vehicles_;
  std::vector<VehicleId> occupied_;  // road cell -> vehicle there at tick-1
};

}  // namespace yard::core
