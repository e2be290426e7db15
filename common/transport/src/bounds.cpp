#include "yard/transport/bounds.hpp"

#include <string>

namespace yard::transport {
namespace {

void require(std::size_t size, std::size_t bound, const char* field) {
  if (size > bound) {
    throw BoundsError(std::string("[yard::transport] ") + field + " has " + std::to_string(size) +
                      " elements, the IDL bound is " + std::to_string(bound));
  }
}

}  // namespace

void check_bounds(const core::TickMessage& s) {
  require(s.stale.size(), core::kMaxStaleVehicles, "Tick.stale");
  require(s.stale_stations.size(), core::kMaxStations, "Tick.stale_stations");
}

void check_bounds(const core::VehicleState& s) {
  require(s.path.size(), core::kMaxPathLength, "VehicleState.path");
}

void check_bounds(const core::StationStatus& s) {
  require(s.occupants.size(), kMaxOccupants, "StationStatus.occupants");
  require(s.admitted.size(), kMaxOccupants, "StationStatus.admitted");
}

void check_bounds(const core::RunConfig& s) {
  require(s.yard_name.size(), kMaxName, "RunConfig.yard_name");
}

void check_bounds(const core::ParticipantStatus& s) {
  require(s.name.size(), kMaxName, "ParticipantStatus.name");
}

}  // namespace yard::transport
