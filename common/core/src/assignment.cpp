#include "yard/core/assignment.hpp"

#include <algorithm>

namespace yard::core {

std::vector<StationKind> eligible_kinds(TaskMask remaining) {
  std::vector<StationKind> kinds;
  for (StationKind k : {StationKind::charging, StationKind::inspection, StationKind::cleaning}) {
    if ((remaining & task_bit(k)) != 0) kinds.push_back(k);
  }
  if (kinds.empty() && (remaining & task_bit(StationKind::loading)) != 0) kinds.push_back(StationKind::loading);
  return kinds;
}

StationId nearest_station_with_room(const Yard& yard, int from_cell, const std::vector<StationKind>& kinds,
                                    const std::vector<int>& used) {
  StationId best = kNoStation;
  int best_distance = kUnreachable;
  for (std::size_t i = 0; i < yard.stations().size(); ++i) {
    const auto id = static_cast<StationId>(i);
    const auto& s = yard.station(id);
    if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end() || used[id] >= s.capacity) continue;
    const int d = yard.distance_to_gate(id, from_cell);
    if (d < best_distance) {  // ties keep the lower station id
      best_distance = d;
      best = id;
    }
  }
  return best;
}

namespace {

bool has_room(const Yard& yard, const std::vector<int>& used, StationId s) {
  return used[s] < yard.station(s).capacity;
}

StationId nearest_with_room(const Yard& yard, const AssignmentRequest& r, const std::vector<StationKind>& kinds,
                            const std::vector<int>& used) {
  return nearest_station_with_room(yard, r.from_cell, kinds, used);
}

StationId park(const Yard& yard, const AssignmentRequest& r, std::vector<int>& used) {
  if (r.inside != kNoStation && yard.station(r.inside).kind == StationKind::parking) return r.inside;
  if (r.previous < yard.stations().size() && yard.station(r.previous).kind == StationKind::parking &&
      has_room(yard, used, r.previous)) {
    ++used[r.previous];
    return r.previous;
  }
  const StationId s = nearest_with_room(yard, r, {StationKind::parking}, used);
  if (s != kNoStation) ++used[s];
  return s;
}

}  // namespace

std::vector<Assignment> assign_stations(const Yard& yard, const std::vector<AssignmentRequest>& requests,
                                        std::vector<int>& used) {
  // Step 1 reads "keeps that assignment if the station has capacity": a place given on an
  // earlier re-plan stays counted for its holder, so a newcomer with a higher score takes
  // only capacity that is free, never the place of a vehicle already driving there. Then
  // the others, highest priority first, get the nearest task station with room (steps 2-3)
  // and only after that parking (step 4), so that a parking place held by a vehicle that now
  // gets a station is free again for the ones that need parking.
  std::vector<Assignment> out(requests.size());
  std::vector<bool> final(requests.size(), false);
  std::vector<bool> holds_parking(requests.size(), false);
  const std::size_t stations = yard.stations().size();
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    out[i].vehicle = r.vehicle;
    if (r.committed) {
      out[i].target = r.previous;
      final[i] = true;
    } else if (r.remaining == 0 && !r.failed_inspection) {
      out[i].target = kToExit;
      final[i] = true;
    } else if (r.previous < stations) {
      const auto& prev = yard.station(r.previous);
      const auto kinds = eligible_kinds(r.remaining);
      const bool task_kind = std::find(kinds.begin(), kinds.end(), prev.kind) != kinds.end();
      if (!r.failed_inspection && task_kind && has_room(yard, used, r.previous)) {
        out[i].target = r.previous;
        ++used[r.previous];
        final[i] = true;
      } else if (prev.kind == StationKind::parking && r.inside != r.previous && has_room(yard, used, r.previous)) {
        ++used[r.previous];
        holds_parking[i] = true;
      }
    }
  }
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    if (final[i] || r.failed_inspection) continue;
    const StationId s = nearest_with_room(yard, r, eligible_kinds(r.remaining), used);
    if (s == kNoStation) continue;
    out[i].target = s;
    ++used[s];
    final[i] = true;
    if (holds_parking[i]) {
      --used[r.previous];
      holds_parking[i] = false;
    }
  }
  for (std::size_t i = 0; i < requests.size(); ++i) {
    if (final[i]) continue;
    const auto& r = requests[i];
    if (holds_parking[i]) {
      out[i].target = r.previous;
      continue;
    }
    out[i].target = park(yard, r, used);
  }
  return out;
}

std::vector<Assignment> assign_stations_literally(const Yard& yard,
                                                  const std::vector<AssignmentRequest>& in_priority_order,
                                                  std::vector<int>& used) {
  std::vector<Assignment> out(in_priority_order.size());
  for (std::size_t i = 0; i < in_priority_order.size(); ++i) {
    const auto& r = in_priority_order[i];
    out[i].vehicle = r.vehicle;
    if (r.committed) {
      out[i].target = r.previous;  // already counted
      continue;
    }
    if (r.remaining == 0 && !r.failed_inspection) {
      out[i].target = kToExit;
      continue;
    }
    if (!r.failed_inspection) {
      const auto kinds = eligible_kinds(r.remaining);
      StationId s = kNoStation;
      if (r.previous < yard.stations().size() &&
          std::find(kinds.begin(), kinds.end(), yard.station(r.previous).kind) != kinds.end() &&
          has_room(yard, used, r.previous)) {
        s = r.previous;  // step 1
      } else {
        s = nearest_with_room(yard, r, kinds, used);  // steps 2-3
      }
      if (s != kNoStation) {
        out[i].target = s;
        ++used[s];
        continue;
      }
    }
    out[i].target = park(yard, r, used);  // step 4
  }
  return out;
}

}  // namespace yard::core
