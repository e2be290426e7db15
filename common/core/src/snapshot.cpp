#include "yard/core/snapshot.hpp"

#include <algorithm>

#include "yard/core/hash.hpp"
#include "yard/core/station_rules.hpp"

namespace yard::core {

const char* to_string(VehicleStatus status) {
  switch (status) {
    case VehicleStatus::waiting_outside:
      return "waiting_outside";
    case VehicleStatus::driving:
      return "driving";
    case VehicleStatus::at_gate:
      return "at_gate";
    case VehicleStatus::in_station:
      return "in_station";
    case VehicleStatus::parked:
      return "parked";
    case VehicleStatus::exited:
      return "exited";
    case VehicleStatus::failed_inspection:
      return "failed_inspection";
    case VehicleStatus::stranded:
      return "stranded";
  }
  return "?";
}

const char* to_string(PolicyKind policy) {
  switch (policy) {
    case PolicyKind::isolated:
      return "isolated";
    case PolicyKind::orchestrated:
      return "orchestrated";
    case PolicyKind::orchestrated_metered:
      return "orchestrated-metered";
    case PolicyKind::adaptive:
      return "adaptive";
  }
  return "?";
}

std::optional<PolicyKind> policy_from_string(const std::string& name) {
  for (auto p :
       {PolicyKind::isolated, PolicyKind::orchestrated, PolicyKind::orchestrated_metered, PolicyKind::adaptive}) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

const char* to_string(Model model) {
  switch (model) {
    case Model::yardmesh:
      return "yardmesh";
    case Model::paper:
      return "paper";
  }
  return "?";
}

std::optional<Model> model_from_string(const std::string& name) {
  for (auto m : {Model::yardmesh, Model::paper}) {
    if (name == to_string(m)) return m;
  }
  return std::nullopt;
}

bool model_defines(Model model, PolicyKind policy) {
  return model == Model::yardmesh || policy == PolicyKind::isolated || policy == PolicyKind::orchestrated;
}

void canonicalize(Snapshot& s, const Yard& yard) {
  auto by_vehicle = [](const auto& a, const auto& b) { return a.vehicle < b.vehicle; };
  std::sort(s.vehicles.begin(), s.vehicles.end(), by_vehicle);
  std::sort(s.arrivals.begin(), s.arrivals.end(), by_vehicle);
  std::sort(s.completions.begin(), s.completions.end(), by_vehicle);
  std::sort(s.failures.begin(), s.failures.end(), by_vehicle);
  std::sort(s.stale.begin(), s.stale.end());
  s.stale.erase(std::unique(s.stale.begin(), s.stale.end()), s.stale.end());
  std::sort(s.stale_stations.begin(), s.stale_stations.end());
  s.stale_stations.erase(std::unique(s.stale_stations.begin(), s.stale_stations.end()), s.stale_stations.end());
  std::vector<StationStatus> stations(yard.stations().size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    stations[i].station = static_cast<StationId>(i);
    stations[i].tick = s.tick - 1;
    stations[i].capacity = static_cast<std::uint16_t>(yard.stations()[i].capacity);
  }
  for (auto& status : s.stations) {
    if (status.station < stations.size()) stations[status.station] = std::move(status);
  }
  for (auto& status : stations) {
    std::sort(status.occupants.begin(), status.occupants.end(), by_vehicle);
    std::sort(status.admitted.begin(), status.admitted.end(), by_vehicle);
  }
  s.stations = std::move(stations);
}

std::uint64_t hash(const Snapshot& s) {
  Fnv1a h;
  h.value(s.tick);
  h.value(s.vehicles.size());
  for (const auto& v : s.vehicles) {
    h.value(v.vehicle);
    h.value(v.tick);
    h.value(v.cell.x);
    h.value(v.cell.y);
    h.value(v.status);
    h.value(v.station);
    h.value(v.bay);
    h.value(v.remaining);
    h.value(v.completed);
    h.value(v.charge_remaining);
    h.value(v.entry_tick);
    h.value(v.trust_micro);
    h.value(v.status_since);
    h.value(v.task_done);
    h.value(v.failed_inspection);
    h.value(v.assignment);
    h.value(v.entry_request);
    h.value(v.request_since);
    h.value(v.tried_stations);
    h.value(v.path.size());
    for (Cell c : v.path) {
      h.value(c.x);
      h.value(c.y);
    }
    h.value(v.plan_blocked);
    h.value(v.priority_micro);
    h.value(v.plan_hash);
  }
  for (const auto& st : s.stations) {
    h.value(st.station);
    h.value(st.tick);
    h.value(st.capacity);
    h.value(st.occupants.size());
    for (const auto& o : st.occupants) {
      h.value(o.vehicle);
      h.value(o.bay);
    }
    h.value(st.admitted.size());
    for (const auto& o : st.admitted) {
      h.value(o.vehicle);
      h.value(o.bay);
    }
  }
  for (const auto& a : s.arrivals) {
    h.value(a.vehicle);
    h.value(a.tick);
    h.value(a.charge_need);
    h.value(a.trust_micro);
  }
  for (const auto& c : s.completions) {
    h.value(c.vehicle);
    h.value(c.station);
    h.value(c.tick);
  }
  for (const auto& f : s.failures) {
    h.value(f.vehicle);
    h.value(f.station);
    h.value(f.tick);
  }
  // Only paced runs have stale vehicles; lockstep digests stay what they were.
  if (!s.stale.empty()) {
    h.value(s.stale.size());
    for (VehicleId id : s.stale) h.value(id);
  }
  if (!s.stale_stations.empty()) {
    h.value(s.stale_stations.size());
    for (StationId id : s.stale_stations) h.value(id);
  }
  return h.digest();
}

VehicleState arrived_vehicle(const Arrival& arrival) {
  VehicleState v;
  v.vehicle = arrival.vehicle;
  v.tick = arrival.tick;
  v.status = VehicleStatus::waiting_outside;
  v.charge_remaining = arrival.charge_need;
  v.entry_tick = arrival.tick;
  v.trust_micro = arrival.trust_micro;
  v.status_since = arrival.tick;
  return v;
}

VehicleState apply_events(const Yard& yard, const Snapshot& s, const VehicleState& previous) {
  VehicleState v = previous;
  v.tick = s.tick;
  auto match = [&](const auto& e) { return e.vehicle == v.vehicle; };
  for (const auto& c : s.completions) {
    if (!match(c) || c.station != v.station || c.station >= yard.stations().size()) continue;
    const StationKind kind = yard.station(c.station).kind;
    if (v.task_done) continue;
    v.task_done = true;
    if (kind != StationKind::parking && (v.remaining & task_bit(kind)) != 0) {
      v.remaining = static_cast<TaskMask>(v.remaining & ~task_bit(kind));
      v.completed = static_cast<std::uint8_t>(v.completed + 1);
    }
    if (kind == StationKind::charging) v.charge_remaining = 0;
  }
  for (const auto& f : s.failures) {
    if (match(f)) v.failed_inspection = true;
  }
  return v;
}

std::vector<VehicleState> vehicles_at_tick(const Yard& yard, const Snapshot& s) {
  std::vector<VehicleState> out;
  out.reserve(s.vehicles.size() + s.arrivals.size());
  for (const auto& previous : s.vehicles) {
    if (previous.status == VehicleStatus::exited) continue;
    out.push_back(apply_events(yard, s, previous));
  }
  for (const auto& a : s.arrivals) {
    if (find_vehicle(s.vehicles, a.vehicle) == nullptr) out.push_back(arrived_vehicle(a));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.vehicle < b.vehicle; });
  return out;
}

bool is_stale(const Snapshot& s, VehicleId vehicle) {
  return std::binary_search(s.stale.begin(), s.stale.end(), vehicle);
}

bool is_stale_station(const Snapshot& s, StationId station) {
  return std::binary_search(s.stale_stations.begin(), s.stale_stations.end(), station);
}

std::vector<int> stale_cells(const Yard& yard, const VehicleState& v) {
  std::vector<int> cells;
  int from = -1;
  if (v.status == VehicleStatus::waiting_outside) {
    from = yard.index(yard.entrance());
    cells.push_back(from);
  } else if (v.status == VehicleStatus::exited) {
    return cells;
  } else if (is_on_road(v) && yard.drivable(v.cell)) {
    from = yard.index(v.cell);
    cells.push_back(from);
    for (Direction d : kDirections) {
      const int next = yard.move(from, d);
      if (next >= 0) cells.push_back(next);
    }
  } else if (v.station < yard.stations().size()) {
    cells.push_back(yard.index(yard.station(v.station).exit));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

const VehicleState* find_vehicle(const std::vector<VehicleState>& sorted, VehicleId vehicle) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), vehicle,
                             [](const VehicleState& v, VehicleId id) { return v.vehicle < id; });
  return it != sorted.end() && it->vehicle == vehicle ? &*it : nullptr;
}

bool admits(const StationStatus& status, VehicleId vehicle, std::int16_t* bay) {
  for (const auto& a : status.admitted) {
    if (a.vehicle == vehicle) {
      if (bay != nullptr) *bay = a.bay;
      return true;
    }
  }
  return false;
}

const VehicleState* outside_queue_head(const std::vector<VehicleState>& vehicles) {
  const VehicleState* head = nullptr;
  for (const auto& v : vehicles) {
    if (v.status != VehicleStatus::waiting_outside) continue;
    if (head == nullptr || v.entry_tick < head->entry_tick ||
        (v.entry_tick == head->entry_tick && v.vehicle < head->vehicle)) {
      head = &v;
    }
  }
  return head;
}

}  // namespace yard::core
