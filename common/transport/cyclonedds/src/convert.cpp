#include "convert.hpp"

#include <algorithm>
#include <cstring>
#include <optional>

namespace yard::transport::cyclonedds {
namespace {

yard_Cell cell(core::Cell c) {
  return yard_Cell{c.x, c.y};
}
core::Cell cell(const yard_Cell& c) {
  return core::Cell{c.x, c.y};
}

template <typename Sequence, typename Element>
Sequence borrow(std::vector<Element>& buffer) {
  Sequence s{};
  s._maximum = static_cast<std::uint32_t>(buffer.size());
  s._length = static_cast<std::uint32_t>(buffer.size());
  s._buffer = buffer.empty() ? nullptr : buffer.data();
  s._release = false;
  return s;
}

std::vector<core::Occupant> occupants(const dds_sequence_yard_Occupant& s) {
  std::vector<core::Occupant> out;
  out.reserve(s._length);
  for (std::uint32_t i = 0; i < s._length; ++i) out.push_back({s._buffer[i].vehicle, s._buffer[i].bay});
  return out;
}

/// A batch's report sequence (0 or 1 element), borrowing `buffer`.
dds_sequence_yard_ParticipantStatus borrow_report(const std::optional<core::ParticipantStatus>& report,
                                                  std::vector<yard_ParticipantStatus>& buffer) {
  buffer.clear();
  if (report) buffer.push_back(to_c(*report));
  return borrow<dds_sequence_yard_ParticipantStatus>(buffer);
}

std::optional<core::ParticipantStatus> report_of(const dds_sequence_yard_ParticipantStatus& s) {
  if (s._length == 0) return std::nullopt;
  return from_c(s._buffer[0]);
}

}  // namespace

yard_RunConfig to_c(const core::RunConfig& in) {
  yard_RunConfig out{};
  out.run_id = in.run_id;
  std::strncpy(out.yard_name, in.yard_name.c_str(), sizeof out.yard_name - 1);
  out.yard_hash = in.yard_hash;
  out.seed = in.seed;
  out.policy = static_cast<std::uint8_t>(in.policy);
  out.demand = in.demand;
  out.window_ticks = in.window_ticks;
  out.vehicle_capacity = in.vehicle_capacity;
  out.paced = in.paced;
  out.policy_hash = in.policy_hash;
  out.model = static_cast<std::uint8_t>(in.model);
  out.open_roster = in.open_roster;
  return out;
}

core::RunConfig from_c(const yard_RunConfig& in) {
  core::RunConfig out;
  out.run_id = in.run_id;
  out.yard_name = std::string(in.yard_name, strnlen(in.yard_name, sizeof in.yard_name));
  out.yard_hash = in.yard_hash;
  out.seed = in.seed;
  out.policy = static_cast<core::PolicyKind>(in.policy);
  out.demand = in.demand;
  out.window_ticks = in.window_ticks;
  out.vehicle_capacity = in.vehicle_capacity;
  out.paced = in.paced;
  out.policy_hash = in.policy_hash;
  out.model = static_cast<core::Model>(in.model);
  out.open_roster = in.open_roster;
  return out;
}

yard_Tick to_c(const core::TickMessage& in, std::vector<std::uint32_t>& stale,
               std::vector<std::uint32_t>& stale_stations) {
  stale.assign(in.stale.begin(), in.stale.end());
  stale_stations.assign(in.stale_stations.begin(), in.stale_stations.end());
  yard_Tick out{};
  out.number = in.tick;
  out.arrivals = in.arrivals;
  out.completions = in.completions;
  out.failures = in.failures;
  out.vehicles_expected = in.vehicles_expected;
  out.final_tick = in.final_tick;
  out.run_id = in.run_id;
  out.stale = borrow<dds_sequence_unsigned_long>(stale);
  out.stale_stations = borrow<dds_sequence_unsigned_long>(stale_stations);
  return out;
}

core::TickMessage from_c(const yard_Tick& in) {
  core::TickMessage out{
      in.number, in.arrivals, in.completions, in.failures, in.vehicles_expected, in.final_tick, in.run_id, {}, {}};
  out.stale.assign(in.stale._buffer, in.stale._buffer + in.stale._length);
  // Validation rejects an id above the station range; narrowing here must not hide one.
  for (std::uint32_t i = 0; i < in.stale_stations._length; ++i) {
    const std::uint32_t id = in.stale_stations._buffer[i];
    out.stale_stations.push_back(id > core::kNoStation ? core::kNoStation : static_cast<core::StationId>(id));
  }
  return out;
}

yard_Arrival to_c(const core::Arrival& in) {
  return yard_Arrival{in.vehicle, in.tick, in.charge_need, in.trust_micro, in.run_id};
}
core::Arrival from_c(const yard_Arrival& in) {
  return core::Arrival{in.vehicle, in.tick_number, in.charge_need, in.trust_micro, in.run_id};
}

yard_TaskCompletion to_c(const core::TaskCompletion& in) {
  return yard_TaskCompletion{in.vehicle, in.station, in.tick, in.run_id};
}
core::TaskCompletion from_c(const yard_TaskCompletion& in) {
  return core::TaskCompletion{in.vehicle, in.station, in.tick_number, in.run_id};
}

yard_InspectionFailure to_c(const core::InspectionFailure& in) {
  return yard_InspectionFailure{in.vehicle, in.station, in.tick, in.run_id};
}
core::InspectionFailure from_c(const yard_InspectionFailure& in) {
  return core::InspectionFailure{in.vehicle, in.station, in.tick_number, in.run_id};
}

yard_VehicleState to_c(const core::VehicleState& in, std::vector<yard_Cell>& cells) {
  cells.clear();
  for (core::Cell c : in.path) cells.push_back(cell(c));
  yard_VehicleState out{};
  out.vehicle = in.vehicle;
  out.tick_number = in.tick;
  out.position = cell(in.cell);
  out.status = static_cast<std::uint8_t>(in.status);
  out.station = in.station;
  out.bay = in.bay;
  out.remaining = in.remaining;
  out.completed = in.completed;
  out.charge_remaining = in.charge_remaining;
  out.entry_tick = in.entry_tick;
  out.trust_micro = in.trust_micro;
  out.status_since = in.status_since;
  out.task_done = in.task_done;
  out.failed_inspection = in.failed_inspection;
  out.assignment = in.assignment;
  out.entry_request = in.entry_request;
  out.request_since = in.request_since;
  out.tried_stations = in.tried_stations;
  out.path = borrow<dds_sequence_yard_Cell>(cells);
  out.plan_blocked = in.plan_blocked;
  out.priority_micro = in.priority_micro;
  out.plan_hash = in.plan_hash;
  out.run_id = in.run_id;
  return out;
}

core::VehicleState from_c(const yard_VehicleState& in) {
  core::VehicleState out;
  out.vehicle = in.vehicle;
  out.tick = in.tick_number;
  out.cell = cell(in.position);
  out.status = static_cast<core::VehicleStatus>(in.status);
  out.station = in.station;
  out.bay = in.bay;
  out.remaining = in.remaining;
  out.completed = in.completed;
  out.charge_remaining = in.charge_remaining;
  out.entry_tick = in.entry_tick;
  out.trust_micro = in.trust_micro;
  out.status_since = in.status_since;
  out.task_done = in.task_done;
  out.failed_inspection = in.failed_inspection;
  out.assignment = in.assignment;
  out.entry_request = in.entry_request;
  out.request_since = in.request_since;
  out.tried_stations = in.tried_stations;
  out.path.reserve(in.path._length);
  for (std::uint32_t i = 0; i < in.path._length; ++i) out.path.push_back(cell(in.path._buffer[i]));
  out.plan_blocked = in.plan_blocked;
  out.priority_micro = in.priority_micro;
  out.plan_hash = in.plan_hash;
  out.run_id = in.run_id;
  return out;
}

yard_VehicleStates to_c(std::uint64_t origin, const Batch<core::VehicleState>& batch,
                        std::vector<std::vector<yard_Cell>>& cells, std::vector<yard_VehicleState>& elements,
                        std::vector<yard_ParticipantStatus>& report) {
  const auto& states = batch.items;
  // Every path's buffer first: growing `cells` afterwards would move them under `elements`.
  cells.resize(std::max(cells.size(), states.size()));
  elements.clear();
  for (std::size_t i = 0; i < states.size(); ++i) elements.push_back(to_c(states[i], cells[i]));
  yard_VehicleStates out{};
  out.origin = origin;
  out.states = borrow<dds_sequence_yard_VehicleState>(elements);
  out.report = borrow_report(batch.report, report);
  return out;
}

Batch<core::VehicleState> from_c(const yard_VehicleStates& in) {
  Batch<core::VehicleState> out;
  out.items.reserve(in.states._length);
  for (std::uint32_t i = 0; i < in.states._length; ++i) out.items.push_back(from_c(in.states._buffer[i]));
  out.report = report_of(in.report);
  return out;
}

yard_StationStatus to_c(const core::StationStatus& in, std::vector<yard_Occupant>& occupants_buffer,
                        std::vector<yard_Occupant>& admitted_buffer) {
  occupants_buffer.clear();
  admitted_buffer.clear();
  for (const auto& o : in.occupants) occupants_buffer.push_back(yard_Occupant{o.vehicle, o.bay});
  for (const auto& o : in.admitted) admitted_buffer.push_back(yard_Occupant{o.vehicle, o.bay});
  yard_StationStatus out{};
  out.station = in.station;
  out.tick_number = in.tick;
  out.capacity = in.capacity;
  out.occupants = borrow<dds_sequence_yard_Occupant>(occupants_buffer);
  out.admitted = borrow<dds_sequence_yard_Occupant>(admitted_buffer);
  out.run_id = in.run_id;
  return out;
}

core::StationStatus from_c(const yard_StationStatus& in) {
  core::StationStatus out;
  out.station = in.station;
  out.tick = in.tick_number;
  out.capacity = in.capacity;
  out.occupants = occupants(in.occupants);
  out.admitted = occupants(in.admitted);
  out.run_id = in.run_id;
  return out;
}

yard_StationStatuses to_c(std::uint64_t origin, const Batch<core::StationStatus>& batch,
                          std::vector<std::vector<yard_Occupant>>& occupants,
                          std::vector<std::vector<yard_Occupant>>& admitted, std::vector<yard_StationStatus>& elements,
                          std::vector<yard_ParticipantStatus>& report) {
  const auto& statuses = batch.items;
  // Every buffer first: growing the outer vectors afterwards would move them under `elements`.
  occupants.resize(std::max(occupants.size(), statuses.size()));
  admitted.resize(std::max(admitted.size(), statuses.size()));
  elements.clear();
  for (std::size_t i = 0; i < statuses.size(); ++i) elements.push_back(to_c(statuses[i], occupants[i], admitted[i]));
  yard_StationStatuses out{};
  out.origin = origin;
  out.statuses = borrow<dds_sequence_yard_StationStatus>(elements);
  out.report = borrow_report(batch.report, report);
  return out;
}

Batch<core::StationStatus> from_c(const yard_StationStatuses& in) {
  Batch<core::StationStatus> out;
  out.items.reserve(in.statuses._length);
  for (std::uint32_t i = 0; i < in.statuses._length; ++i) out.items.push_back(from_c(in.statuses._buffer[i]));
  out.report = report_of(in.report);
  return out;
}

yard_ParticipantStatus to_c(const core::ParticipantStatus& in) {
  yard_ParticipantStatus out{};
  std::strncpy(out.name, in.name.c_str(), sizeof out.name - 1);
  out.role = static_cast<std::uint8_t>(in.role);
  out.first_vehicle = in.first_vehicle;
  out.last_vehicle = in.last_vehicle;
  out.tick_number = in.tick;
  out.run_id = in.run_id;
  out.matched_readers = in.matched_readers;
  out.matched_writers = in.matched_writers;
  return out;
}

core::ParticipantStatus from_c(const yard_ParticipantStatus& in) {
  core::ParticipantStatus out;
  out.name = std::string(in.name, strnlen(in.name, sizeof in.name));
  out.role = static_cast<core::ParticipantRole>(in.role);
  out.first_vehicle = in.first_vehicle;
  out.last_vehicle = in.last_vehicle;
  out.tick = in.tick_number;
  out.run_id = in.run_id;
  out.matched_readers = in.matched_readers;
  out.matched_writers = in.matched_writers;
  return out;
}

}  // namespace yard::transport::cyclonedds
