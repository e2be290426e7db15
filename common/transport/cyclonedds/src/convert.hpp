#pragma once
// Domain structs <-> Cyclone's generated C structs (idl/yard.idl). The only place that knows
// both. to_c() results borrow the domain object's buffers: keep it alive while writing.

#include "yard.h"
#include "yard/core/messages.hpp"
#include "yard/transport/batching.hpp"

namespace yard::transport::cyclonedds {

yard_RunConfig to_c(const core::RunConfig& in);
core::RunConfig from_c(const yard_RunConfig& in);
/// `stale` and `stale_stations` are scratch space that must outlive the returned struct.
yard_Tick to_c(const core::TickMessage& in, std::vector<std::uint32_t>& stale,
               std::vector<std::uint32_t>& stale_stations);
core::TickMessage from_c(const yard_Tick& in);
yard_Arrival to_c(const core::Arrival& in);
core::Arrival from_c(const yard_Arrival& in);
yard_TaskCompletion to_c(const core::TaskCompletion& in);
core::TaskCompletion from_c(const yard_TaskCompletion& in);
yard_InspectionFailure to_c(const core::InspectionFailure& in);
core::InspectionFailure from_c(const yard_InspectionFailure& in);
/// `cells` is scratch space that must outlive the returned struct.
yard_VehicleState to_c(const core::VehicleState& in, std::vector<yard_Cell>& cells);
core::VehicleState from_c(const yard_VehicleState& in);
/// `batch` under `origin`. `cells`, `elements` and `report` are scratch space that must
/// outlive the returned struct.
yard_VehicleStates to_c(std::uint64_t origin, const Batch<core::VehicleState>& batch,
                        std::vector<std::vector<yard_Cell>>& cells, std::vector<yard_VehicleState>& elements,
                        std::vector<yard_ParticipantStatus>& report);
Batch<core::VehicleState> from_c(const yard_VehicleStates& in);
yard_StationStatus to_c(const core::StationStatus& in, std::vector<yard_Occupant>& occupants,
                        std::vector<yard_Occupant>& admitted);
core::StationStatus from_c(const yard_StationStatus& in);
/// `batch` under `origin`. `occupants`, `admitted`, `elements` and `report` are scratch space
/// that must outlive the returned struct.
yard_StationStatuses to_c(std::uint64_t origin, const Batch<core::StationStatus>& batch,
                          std::vector<std::vector<yard_Occupant>>& occupants,
                          std::vector<std::vector<yard_Occupant>>& admitted, std::vector<yard_StationStatus>& elements,
                          std::vector<yard_ParticipantStatus>& report);
Batch<core::StationStatus> from_c(const yard_StationStatuses& in);
yard_ParticipantStatus to_c(const core::ParticipantStatus& in);
core::ParticipantStatus from_c(const yard_ParticipantStatus& in);

}  // namespace yard::transport::cyclonedds
