#pragma once
// Small hand-made yards for unit tests, as yard-file text.

#include <string>
#include <vector>

#include "yard/config/yard_file.hpp"

namespace yard::test {

/// Two two-way corridors (rows 2 and 4) joined at both ends; every kind of station has two
/// bays: C (charging), I (inspection), W (cleaning) above row 2; L (loading), P (parking),
/// D (a second charging station) below row 4. Entrance (0,2), exit (11,2).
inline const char* kCorridorYard = R"(name: corridor
map: |
  ############
  #CC#II#WW###
  E..........X
  #.########.#
  #..........#
  #LL#PP#DD###
  ############
stations:
  - {name: charge-1, kind: charging, symbol: C, capacity: 2, gate: [1, 2], exit: [2, 2]}
  - {name: inspect, kind: inspection, symbol: I, capacity: 2, gate: [4, 2], exit: [5, 2]}
  - {name: wash, kind: cleaning, symbol: W, capacity: 2, gate: [7, 2], exit: [8, 2]}
  - {name: load, kind: loading, symbol: L, capacity: 2, gate: [1, 4], exit: [2, 4]}
  - {name: park, kind: parking, symbol: P, capacity: 2, gate: [4, 4], exit: [5, 4]}
  - {name: charge-2, kind: charging, symbol: D, capacity: 2, gate: [7, 4], exit: [8, 4]}
)";

inline core::Yard corridor_yard() {
  return config::load_yard_text(kCorridorYard, "corridor.yaml");
}

inline core::Yard preset(const std::string& name) {
  return config::load_yard_file(config::resolve_yard_path(name));
}

/// Every station id of `yard`, for a stations host that serves them all.
inline std::vector<core::StationId> every_station(const core::Yard& yard) {
  std::vector<core::StationId> all;
  for (std::size_t i = 0; i < yard.stations().size(); ++i) all.push_back(static_cast<core::StationId>(i));
  return all;
}

}  // namespace yard::test
