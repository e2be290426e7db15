#include "yard/view/trace_reader.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace yard::view {
namespace {

using nlohmann::json;

constexpr std::uint32_t kMostVehicles = 1'000'000;

/// Reports a fault of line `line` of the trace.
class LineError {
 public:
  LineError(const std::string& path, std::size_t line) : where_(path + ":" + std::to_string(line) + ": ") {}
  [[noreturn]] void fail(const std::string& what) const { throw TraceError(where_ + what); }

 private:
  std::string where_;
};

core::Cell cell_of(const json& j, const LineError& at, const char* key) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() || !j[1].is_number_integer()) {
    at.fail(std::string(key) + " is not a cell [x, y]");
  }
  const auto x = j[0].get<std::int64_t>();
  const auto y = j[1].get<std::int64_t>();
  if (x < 0 || y < 0 || x > 32767 || y > 32767) at.fail(std::string(key) + " is off the map");
  return core::Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)};
}

const json& field(const json& j, const char* key, const LineError& at) {
  const auto it = j.find(key);
  if (it == j.end()) at.fail(std::string("no \"") + key + "\"");
  return *it;
}

/// The yard of the header, validated as a yard file is. The header gives each station's bays
/// but not its map symbol, which is the map's character at its first bay.
core::Yard yard_of(const json& y, const LineError& at) {
  core::YardSpec spec;
  try {
    spec.name = field(y, "name", at).get<std::string>();
    spec.map = field(y, "map", at).get<std::vector<std::string>>();
    for (const auto& s : field(y, "stations", at)) {
      core::StationSpec st;
      st.name = field(s, "name", at).get<std::string>();
      const auto kind = core::station_kind_from_string(field(s, "kind", at).get<std::string>());
      if (!kind) at.fail("station " + st.name + ": unknown kind");
      st.kind = *kind;
      st.capacity = field(s, "capacity", at).get<int>();
      st.gate = cell_of(field(s, "gate", at), at, "gate");
      st.exit = cell_of(field(s, "exit", at), at, "exit");
      const auto& bays = field(s, "bays", at);
      if (!bays.is_array() || bays.empty()) at.fail("station " + st.name + ": no bays");
      const core::Cell first = cell_of(bays[0], at, "bays[0]");
      const auto row = static_cast<std::size_t>(first.y);
      if (row >= spec.map.size() || static_cast<std::size_t>(first.x) >= spec.map[row].size()) {
        at.fail("station " + st.name + ": bay off the map");
      }
      st.symbol = spec.map[row][static_cast<std::size_t>(first.x)];
      spec.stations.push_back(st);
    }
  } catch (const json::exception& e) {
    at.fail(std::string("yard: ") + e.what());
  }
  try {
    return core::Yard::build(spec);
  } catch (const core::YardError& e) {
    at.fail(std::string("the header's yard is not valid: ") + e.what());
  }
}

std::optional<core::VehicleStatus> status_named(const std::string& name) {
  for (int s = 0; s <= static_cast<int>(core::VehicleStatus::stranded); ++s) {
    const auto status = static_cast<core::VehicleStatus>(s);
    if (name == core::to_string(status)) return status;
  }
  return std::nullopt;
}

void read_vehicle(const json& j, const LineError& at, Timeline& timeline) {
  const auto& yard = timeline.yard();
  const auto& v = field(j, "v", at);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() >= kMostVehicles) at.fail("\"v\" is not a vehicle id");
  VehicleChange change;
  change.t = field(j, "t", at).get<core::Tick>();
  const auto& cell = field(j, "cell", at);
  if (!cell.is_null()) {
    change.cell = cell_of(cell, at, "cell");
    if (!yard.contains(change.cell)) at.fail("cell is off the map");
  }
  const auto status = status_named(field(j, "status", at).get<std::string>());
  if (!status) at.fail("unknown status");
  change.status = *status;
  const auto& station = field(j, "station", at);
  if (!station.is_null()) {
    try {
      change.station = yard.station_id(station.get<std::string>());
    } catch (const std::out_of_range&) {
      at.fail("no station named " + station.dump() + " in the yard");
    }
  }
  if (!timeline.record(v.get<core::VehicleId>(), change)) at.fail("vehicle line older than the vehicle's last");
  timeline.reached(change.t);
}

void read_end(const json& j, const LineError& at, Timeline& timeline) {
  RunOutcome outcome;
  outcome.result = field(j, "result", at).get<std::string>();
  if (outcome.result != "completed" && outcome.result != "facility_failure" && outcome.result != "gridlock") {
    at.fail("unknown result \"" + outcome.result + "\"");
  }
  const auto& failure = field(j, "failure_tick", at);
  if (!failure.is_null()) outcome.failure = failure.get<core::Tick>();
  outcome.cause = field(j, "cause", at).get<std::string>();
  const auto end = field(j, "t", at).get<core::Tick>();
  if (end < 0 || (outcome.failure && (*outcome.failure < 0 || *outcome.failure > end))) at.fail("ticks out of order");
  timeline.finish(end, std::move(outcome));
}

std::unique_ptr<Timeline> read_header(const std::string& text, const LineError& at) {
  json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("type", "") != "header") {
    at.fail("not a trace: its first line is not a header (docs/trace-format.md)");
  }
  RunInfo info;
  try {
    info.seed = field(j, "seed", at).get<std::uint64_t>();
    info.policy = field(j, "policy", at).get<std::string>();
    info.demand = field(j, "demand", at).get<std::uint32_t>();
    info.tick_seconds = field(j, "tick_seconds", at).get<double>();
  } catch (const json::exception& e) {
    at.fail(e.what());
  }
  return std::make_unique<Timeline>(yard_of(field(j, "yard", at), at), info);
}

}  // namespace

std::unique_ptr<Timeline> read_trace(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    const std::string partial =
        std::ifstream(path + ".partial") ? " (" + path + ".partial is a run still being written)" : "";
    throw TraceError("cannot read trace " + path + ": " + std::strerror(errno) + partial);
  }
  std::string text;
  if (!std::getline(in, text)) throw TraceError(path + ": empty, not a trace");
  auto timeline = read_header(text, LineError(path, 1));
  timeline->reached(0);
  bool ended = false;
  for (std::size_t line = 2; std::getline(in, text); ++line) {
    const LineError at(path, line);
    if (ended) at.fail("a line after the end line");
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      at.fail(in.eof() ? "the trace ends inside this line: it was cut short" : "not JSON");
    }
    try {
      const auto type = field(j, "type", at).get<std::string>();
      if (type == "vehicle") {
        read_vehicle(j, at, *timeline);
      } else if (type == "end") {
        read_end(j, at, *timeline);
        ended = true;
      } else if (type != "task") {
        at.fail("unknown line type \"" + type + "\"");
      }
    } catch (const json::exception& e) {
      at.fail(e.what());
    }
  }
  if (!ended) {
    throw TraceError(path + ": no end line: the trace was cut short (yardsim writes " + path +
                     ".partial until the run ends)");
  }
  return timeline;
}

}  // namespace yard::view
