#pragma once
// Domain structs <-> the classes fastddsgen generates from idl/yard.idl (namespace ::yard).
// The only place that knows both.

#include "yard.h"
#include "yard/core/messages.hpp"
#include "yard/transport/batching.hpp"

namespace yard::transport::fastdds {

::yard::RunConfig to_dds(const core::RunConfig& in);
core::RunConfig from_dds(const ::yard::RunConfig& in);
::yard::Tick to_dds(const core::TickMessage& in);
core::TickMessage from_dds(const ::yard::Tick& in);
::yard::Arrival to_dds(const core::Arrival& in);
core::Arrival from_dds(const ::yard::Arrival& in);
::yard::TaskCompletion to_dds(const core::TaskCompletion& in);
core::TaskCompletion from_dds(const ::yard::TaskCompletion& in);
::yard::InspectionFailure to_dds(const core::InspectionFailure& in);
core::InspectionFailure from_dds(const ::yard::InspectionFailure& in);
::yard::VehicleState to_dds(const core::VehicleState& in);
core::VehicleState from_dds(const ::yard::VehicleState& in);
/// `batch` under `origin`.
::yard::VehicleStates to_dds(std::uint64_t origin, const Batch<core::VehicleState>& batch);
Batch<core::VehicleState> from_dds(const ::yard::VehicleStates& in);
::yard::StationStatus to_dds(const core::StationStatus& in);
core::StationStatus from_dds(const ::yard::StationStatus& in);
/// `batch` under `origin`.
::yard::StationStatuses to_dds(std::uint64_t origin, const Batch<core::StationStatus>& batch);
Batch<core::StationStatus> from_dds(const ::yard::StationStatuses& in);
::yard::ParticipantStatus to_dds(const core::ParticipantStatus& in);
core::ParticipantStatus from_dds(const ::yard::ParticipantStatus& in);

}  // namespace yard::transport::fastdds
