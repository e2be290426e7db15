#include "yard/transport/batching.hpp"

#include "yard/transport/bounds.hpp"

namespace yard::transport {

ReportCarrier report_carrier(Role role) {
  switch (role) {
    case Role::vehicles:
    case Role::any:
      return ReportCarrier::vehicle_states;
    case Role::stations:
      return ReportCarrier::station_statuses;
    case Role::world:
    case Role::monitor:
      break;
  }
  return ReportCarrier::none;
}

bool Outbox::hold(const core::VehicleState& state) {
  vehicles_.items.push_back(state);
  return vehicles_.items.size() == kMaxBatchStates;
}

bool Outbox::hold(const core::StationStatus& status) {
  stations_.items.push_back(status);
  return stations_.items.size() == kMaxBatchStations;
}

bool Outbox::hold(const core::ParticipantStatus& status) {
  if (status.tick < 0) return false;
  switch (carrier_) {
    case ReportCarrier::vehicle_states:
      vehicles_.report = status;
      return true;
    case ReportCarrier::station_statuses:
      stations_.report = status;
      return true;
    case ReportCarrier::none:
      break;
  }
  return false;
}

void BatchInbox::clear() {
  states_.clear();
  stations_.clear();
  reports_.clear();
}

}  // namespace yard::transport
