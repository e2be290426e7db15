#include "convert.hpp"

namespace yard::transport::fastdds {
namespace {

::yard::Cell cell(core::Cell c) {
  ::yard::Cell out;
  out.x(c.x);
  out.y(c.y);
  return out;
}
core::Cell cell(const ::yard::Cell& c) {
  return core::Cell{c.x(), c.y()};
}

std::vector<::yard::Occupant> occupants(const std::vector<core::Occupant>& in) {
  std::vector<::yard::Occupant> out;
  out.reserve(in.size());
  for (const auto& o : in) {
    ::yard::Occupant x;
    x.vehicle(o.vehicle);
    x.bay(o.bay);
    out.push_back(x);
  }
  return out;
}

std::vector<core::Occupant> occupants(const std::vector<::yard::Occupant>& in) {
  std::vector<core::Occupant> out;
  out.reserve(in.size());
  for (const auto& o : in) out.push_back({o.vehicle(), o.bay()});
  return out;
}

}  // namespace

::yard::RunConfig to_dds(const core::RunConfig& in) {
  ::yard::RunConfig out;
  out.run_id(in.run_id);
  out.yard_name(in.yard_name);
  out.yard_hash(in.yard_hash);
  out.seed(in.seed);
  out.policy(static_cast<std::uint8_t>(in.policy));
  out.demand(in.demand);
  out.window_ticks(in.window_ticks);
  out.vehicle_capacity(in.vehicle_capacity);
  out.paced(in.paced);
  out.policy_hash(in.policy_hash);
  out.model(static_cast<std::uint8_t>(in.model));
  out.open_roster(in.open_roster);
  return out;
}

core::RunConfig from_dds(const ::yard::RunConfig& in) {
  core::RunConfig out;
  out.run_id = in.run_id();
  out.yard_name = in.yard_name().to_string();
  out.yard_hash = in.yard_hash();
  out.seed = in.seed();
  out.policy = static_cast<core::PolicyKind>(in.policy());
  out.demand = in.demand();
  out.window_ticks = in.window_ticks();
  out.vehicle_capacity = in.vehicle_capacity();
  out.paced = in.paced();
  out.policy_hash = in.policy_hash();
  out.model = static_cast<core::Model>(in.model());
  out.open_roster = in.open_roster();
  return out;
}

::yard::Tick to_dds(const core::TickMessage& in) {
  ::yard::Tick out;
  out.number(in.tick);
  out.arrivals(in.arrivals);
  out.completions(in.completions);
  out.failures(in.failures);
  out.vehicles_expected(in.vehicles_expected);
  out.final_tick(in.final_tick);
  out.run_id(in.run_id);
  out.stale().assign(in.stale.begin(), in.stale.end());
  out.stale_stations().assign(in.stale_stations.begin(), in.stale_stations.end());
  return out;
}

core::TickMessage from_dds(const ::yard::Tick& in) {
  core::TickMessage out{in.number(),
                        in.arrivals(),
                        in.completions(),
                        in.failures(),
                        in.vehicles_expected(),
                        in.final_tick(),
                        in.run_id(),
                        {},
                        {}};
  out.stale.assign(in.stale().begin(), in.stale().end());
  // Validation rejects an id above the station range; narrowing here must not hide one.
  for (const std::uint32_t id : in.stale_stations()) {
    out.stale_stations.push_back(id > core::kNoStation ? core::kNoStation : static_cast<core::StationId>(id));
  }
  return out;
}

::yard::Arrival to_dds(const core::Arrival& in) {
  ::yard::Arrival out;
  out.vehicle(in.vehicle);
  out.tick_number(in.tick);
  out.charge_need(in.charge_need);
  out.trust_micro(in.trust_micro);
  out.run_id(in.run_id);
  return out;
}

core::Arrival from_dds(const ::yard::Arrival& in) {
  return core::Arrival{in.vehicle(), in.tick_number(), in.charge_need(), in.trust_micro(), in.run_id()};
}

::yard::TaskCompletion to_dds(const core::TaskCompletion& in) {
  ::yard::TaskCompletion out;
  out.vehicle(in.vehicle);
  out.station(in.station);
  out.tick_number(in.tick);
  out.run_id(in.run_id);
  return out;
}

core::TaskCompletion from_dds(const ::yard::TaskCompletion& in) {
  return core::TaskCompletion{in.vehicle(), in.station(), in.tick_number(), in.run_id()};
}

::yard::InspectionFailure to_dds(const core::InspectionFailure& in) {
  ::yard::InspectionFailure out;
  out.vehicle(in.vehicle);
  out.station(in.station);
  out.tick_number(in.tick);
  out.run_id(in.run_id);
  return out;
}

core::InspectionFailure from_dds(const ::yard::InspectionFailure& in) {
  return core::InspectionFailure{in.vehicle(), in.station(), in.tick_number(), in.run_id()};
}

::yard::VehicleState to_dds(const core::VehicleState& in) {
  ::yard::VehicleState out;
  out.vehicle(in.vehicle);
  out.tick_number(in.tick);
  out.position(cell(in.cell));
  out.status(static_cast<std::uint8_t>(in.status));
  out.station(in.station);
  out.bay(in.bay);
  out.remaining(in.remaining);
  out.completed(in.completed);
  out.charge_remaining(in.charge_remaining);
  out.entry_tick(in.entry_tick);
  out.trust_micro(in.trust_micro);
  out.status_since(in.status_since);
  out.task_done(in.task_done);
  out.failed_inspection(in.failed_inspection);
  out.assignment(in.assignment);
  out.entry_request(in.entry_request);
  out.request_since(in.request_since);
  out.tried_stations(in.tried_stations);
  out.path().reserve(in.path.size());
  for (core::Cell c : in.path) out.path().push_back(cell(c));
  out.plan_blocked(in.plan_blocked);
  out.priority_micro(in.priority_micro);
  out.plan_hash(in.plan_hash);
  out.run_id(in.run_id);
  return out;
}

core::VehicleState from_dds(const ::yard::VehicleState& in) {
  core::VehicleState out;
  out.vehicle = in.vehicle();
  out.tick = in.tick_number();
  out.cell = cell(in.position());
  out.status = static_cast<core::VehicleStatus>(in.status());
  out.station = in.station();
  out.bay = in.bay();
  out.remaining = in.remaining();
  out.completed = in.completed();
  out.charge_remaining = in.charge_remaining();
  out.entry_tick = in.entry_tick();
  out.trust_micro = in.trust_micro();
  out.status_since = in.status_since();
  out.task_done = in.task_done();
  out.failed_inspection = in.failed_inspection();
  out.assignment = in.assignment();
  out.entry_request = in.entry_request();
  out.request_since = in.request_since();
  out.tried_stations = in.tried_stations();
  out.path.reserve(in.path().size());
  for (const auto& c : in.path()) out.path.push_back(cell(c));
  out.plan_blocked = in.plan_blocked();
  out.priority_micro = in.priority_micro();
  out.plan_hash = in.plan_hash();
  out.run_id = in.run_id();
  return out;
}

::yard::VehicleStates to_dds(std::uint64_t origin, const Batch<core::VehicleState>& batch) {
  ::yard::VehicleStates out;
  out.origin(origin);
  out.states().reserve(batch.items.size());
  for (const auto& s : batch.items) out.states().push_back(to_dds(s));
  if (batch.report) out.report().push_back(to_dds(*batch.report));
  return out;
}

Batch<core::VehicleState> from_dds(const ::yard::VehicleStates& in) {
  Batch<core::VehicleState> out;
  out.items.reserve(in.states().size());
  for (const auto& s : in.states()) out.items.push_back(from_dds(s));
  if (!in.report().empty()) out.report = from_dds(in.report().front());
  return out;
}

::yard::StationStatus to_dds(const core::StationStatus& in) {
  ::yard::StationStatus out;
  out.station(in.station);
  out.tick_number(in.tick);
  out.capacity(in.capacity);
  out.occupants(occupants(in.occupants));
  out.admitted(occupants(in.admitted));
  out.run_id(in.run_id);
  return out;
}

core::StationStatus from_dds(const ::yard::StationStatus& in) {
  core::StationStatus out;
  out.station = in.station();
  out.tick = in.tick_number();
  out.capacity = in.capacity();
  out.occupants = occupants(in.occupants());
  out.admitted = occupants(in.admitted());
  out.run_id = in.run_id();
  return out;
}

::yard::StationStatuses to_dds(std::uint64_t origin, const Batch<core::StationStatus>& batch) {
  ::yard::StationStatuses out;
  out.origin(origin);
  out.statuses().reserve(batch.items.size());
  for (const auto& s : batch.items) out.statuses().push_back(to_dds(s));
  if (batch.report) out.report().push_back(to_dds(*batch.report));
  return out;
}

Batch<core::StationStatus> from_dds(const ::yard::StationStatuses& in) {
  Batch<core::StationStatus> out;
  out.items.reserve(in.statuses().size());
  for (const auto& s : in.statuses()) out.items.push_back(from_dds(s));
  if (!in.report().empty()) out.report = from_dds(in.report().front());
  return out;
}

::yard::ParticipantStatus to_dds(const core::ParticipantStatus& in) {
  ::yard::ParticipantStatus out;
  out.name(in.name);
  out.role(static_cast<std::uint8_t>(in.role));
  out.first_vehicle(in.first_vehicle);
  out.last_vehicle(in.last_vehicle);
  out.tick_number(in.tick);
  out.run_id(in.run_id);
  out.matched_readers(in.matched_readers);
  out.matched_writers(in.matched_writers);
  return out;
}

core::ParticipantStatus from_dds(const ::yard::ParticipantStatus& in) {
  core::ParticipantStatus out;
  out.name = in.name().to_string();
  out.role = static_cast<core::ParticipantRole>(in.role());
  out.first_vehicle = in.first_vehicle();
  out.last_vehicle = in.last_vehicle();
  out.tick = in.tick_number();
  out.run_id = in.run_id();
  out.matched_readers = in.matched_readers();
  out.matched_writers = in.matched_writers();
  return out;
}

}  // namespace yard::transport::fastdds
