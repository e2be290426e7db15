#include "yard/view/api.hpp"

#include <cmath>
#include <cstdio>

#include "yard/sim/trace.hpp"

namespace yard::view {
namespace {

using nlohmann::ordered_json;

ordered_json cell_json(core::Cell c) {
  return c.on_grid() ? ordered_json::array({c.x, c.y}) : ordered_json(nullptr);
}

ordered_json outcome_json(const RunOutcome& outcome) {
  ordered_json j;
  j["result"] = outcome.result;
  j["failure_tick"] = outcome.failure ? ordered_json(*outcome.failure) : ordered_json(nullptr);
  j["cause"] = outcome.cause;
  return j;
}

}  // namespace

std::string clock_text(core::Tick t) {
  const auto seconds = static_cast<long>(std::lround(core::seconds_from_ticks(t)));
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld", seconds / 3600, seconds / 60 % 60, seconds % 60);
  return text;
}

ordered_json run_json(const Timeline& timeline, bool live) {
  const auto& info = timeline.info();
  ordered_json j;
  j["mode"] = live ? "live" : "replay";
  j["yard"] = timeline.yard().name();
  j["seed"] = info.seed;
  j["policy"] = info.policy;
  j["demand"] = info.demand;
  j["tick_seconds"] = info.tick_seconds;
  j["newest"] = timeline.newest();
  if (const auto over = timeline.outcome()) {
    j["end_tick"] = over->first;
    j["outcome"] = outcome_json(over->second);
  } else {
    j["end_tick"] = nullptr;
    j["outcome"] = nullptr;
  }
  return j;
}

ordered_json state_json(const Timeline& timeline, const YardState& state) {
  const auto& yard = timeline.yard();
  ordered_json j;
  j["t"] = state.t;
  j["clock"] = clock_text(state.t);
  auto vehicles = ordered_json::array();
  for (const auto& v : state.vehicles) {
    ordered_json o;
    o["v"] = v.vehicle;
    o["cell"] = cell_json(v.now.cell);
    o["status"] = core::to_string(v.now.status);
    o["station"] =
        v.now.station < yard.stations().size() ? ordered_json(yard.station(v.now.station).name) : ordered_json(nullptr);
    if (!v.path.empty()) {
      auto path = ordered_json::array();
      for (core::Cell c : v.path) path.push_back(cell_json(c));
      o["path"] = path;
    }
    vehicles.push_back(o);
  }
  j["vehicles"] = vehicles;
  auto stations = ordered_json::array();
  for (const auto& s : state.stations) {
    const auto& station = yard.station(s.station);
    stations.push_back(ordered_json{{"name", station.name},
                                    {"kind", core::to_string(station.kind)},
                                    {"capacity", station.capacity},
                                    {"occupants", s.occupants}});
  }
  j["stations"] = stations;
  j["arrivals"] = state.arrivals;
  j["exited"] = state.exited;
  j["throughput_per_hour"] = state.throughput_per_hour;
  if (state.failure) {
    auto failure = outcome_json(*state.failure);
    auto cells = ordered_json::array();
    for (core::Cell c : state.failure_cells) cells.push_back(cell_json(c));
    failure["cells"] = cells;
    j["failure"] = failure;
  } else {
    j["failure"] = nullptr;
  }
  return j;
}

}  // namespace yard::view
