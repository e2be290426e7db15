#pragma once
/// Station agents: each owns its own capacity, admits the vehicles asking at its gate and
/// broadcasts its utilization. One host serves one station or all of a yard's, over one Bus.
/// Not thread-safe; drive it from one thread.

#include <vector>

#include "yard/core/station_rules.hpp"
#include "yard/transport/lockstep.hpp"

namespace yard::station {

class StationHost {
 public:
  /// `stations` are the ids this host serves; `bus` must outlive the host. Announces itself
  /// on ParticipantStatus at once, and after every tick it decides.
  StationHost(const core::Yard& yard, transport::Bus& bus, std::vector<core::StationId> stations);

  /// Decides and publishes tick k if its Tick and events are here. Returns false if not yet.
  bool step(core::Tick k);
  [[nodiscard]] bool finished() const { return finished_; }

 private:
  const core::Yard& yard_;
  transport::Bus& bus_;
  transport::LockstepInbox inbox_;
  std::vector<core::StationId> stations_;
  std::vector<core::StationStatus> last_;
  bool finished_ = false;
  core::ParticipantStatus presence_;
};

}  // namespace yard::station
