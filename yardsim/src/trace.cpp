#include "yard/sim/trace.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace yard::sim {
namespace {

nlohmann::ordered_json cell_json(core::Cell c) {
  return nlohmann::ordered_json::array({c.x, c.y});
}

}  // namespace

nlohmann::ordered_json yard_json(const core::Yard& yard) {
  nlohmann::ordered_json y;
  y["name"] = yard.name();
  y["map"] = yard.map();
  y["entrance"] = cell_json(yard.entrance());
  y["exit"] = cell_json(yard.exit());
  auto stations = nlohmann::ordered_json::array();
  for (const auto& s : yard.stations()) {
    nlohmann::ordered_json st;
    st["name"] = s.name;
    st["kind"] = core::to_string(s.kind);
    st["capacity"] = s.capacity;
    st["gate"] = cell_json(s.gate);
    st["exit"] = cell_json(s.exit);
    auto bays = nlohmann::ordered_json::array();
    for (core::Cell b : s.bays) bays.push_back(cell_json(b));
    st["bays"] = bays;
    stations.push_back(st);
  }
  y["stations"] = stations;
  return y;
}

std::string stranded_cause(const core::Yard& yard, const core::VehicleState& state) {
  std::string where = "at the entrance";
  if (state.station < yard.stations().size())
    where = "leaving " + yard.station(state.station).name;
  else if (state.cell.on_grid())
    where = "at [" + std::to_string(state.cell.x) + ", " + std::to_string(state.cell.y) + "]";
  return "vehicle " + std::to_string(state.vehicle) + " stranded " + where +
         ": no station it may enter and no parking with room";
}

std::string road_gridlock_cause(core::Tick ticks) {
  return "no vehicle on the road moved for " + std::to_string(std::lround(core::seconds_from_ticks(ticks) / 60.0)) +
         " min";
}

std::string drain_gridlock_cause(core::Tick ticks) {
  return "no vehicle left the yard for " + std::to_string(std::lround(core::seconds_from_ticks(ticks) / 60.0)) +
         " min after the window";
}

void TraceWriter::header(const core::Yard& yard, std::uint64_t seed, core::PolicyKind policy, core::Model model,
                         std::uint32_t demand) {
  nlohmann::ordered_json j;
  j["type"] = "header";
  j["seed"] = seed;
  j["policy"] = core::to_string(policy);
  j["model"] = core::to_string(model);
  j["demand"] = demand;
  j["tick_seconds"] = core::kTickSeconds;
  j["yard"] = yard_json(yard);
  out_ << j.dump() << '\n';
}

void TraceWriter::vehicle(const core::Yard& yard, core::Tick t, const core::VehicleState& v) {
  out_ << R"({"type":"vehicle","t":)" << t << R"(,"v":)" << v.vehicle << R"(,"cell":)";
  if (v.cell.on_grid())
    out_ << '[' << v.cell.x << ',' << v.cell.y << ']';
  else
    out_ << "null";
  out_ << R"(,"status":")" << core::to_string(v.status) << R"(","station":)";
  if (v.station < yard.stations().size())
    out_ << '"' << yard.station(v.station).name << '"';
  else
    out_ << "null";
  out_ << "}\n";
}

void TraceWriter::task(const core::Yard& yard, core::Tick t, core::VehicleId vehicle, core::StationId station,
                       bool start) {
  const auto& s = yard.station(station);
  out_ << R"({"type":"task","t":)" << t << R"(,"v":)" << vehicle << R"(,"station":")" << s.name << R"(","kind":")"
       << core::to_string(s.kind) << R"(","event":")" << (start ? "start" : "end") << "\"}\n";
}

void TraceWriter::end(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["type"] = "end";
  j["t"] = s.end_tick;
  j["result"] = to_string(s.result);
  j["exited"] = s.exited;
  j["collisions"] = s.collisions;
  j["arrivals"] = s.arrivals;
  j["failure_tick"] = s.failure_tick >= 0 ? nlohmann::ordered_json(s.failure_tick) : nlohmann::ordered_json(nullptr);
  j["cause"] = s.cause;
  j["capacity_violations"] = s.capacity_violations;
  j["illegal_moves"] = s.illegal_moves;
  out_ << j.dump() << '\n';
  out_.flush();
}

}  // namespace yard::sim
