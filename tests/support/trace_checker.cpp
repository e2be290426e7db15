#include "trace_checker.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace yard::test {
namespace {

struct StationInfo {
  std::string kind;
  int capacity = 0;
  std::pair<int, int> gate, exit;
};

struct VehicleTrack {
  bool has_cell = false;
  std::pair<int, int> cell{-1, -1};
  std::string status;
  std::string station;
  std::set<std::string> ended;  // task kinds ended
  std::set<std::string> running;
  long last_t = -1;
};

using Cell = std::pair<int, int>;

}  // namespace

TraceReport check_trace(std::istream& in) {
  TraceReport report;
  auto violate = [&](const std::string& what) {
    if (report.violations.size() < 20) report.violations.push_back(what);
    ++report.violation_count;
  };
  std::vector<std::string> map;
  std::map<std::string, StationInfo> stations;
  std::map<long, VehicleTrack> vehicles;
  auto drivable = [&](Cell c) {
    if (c.second < 0 || c.second >= static_cast<int>(map.size()) || c.first < 0 ||
        c.first >= static_cast<int>(map[static_cast<std::size_t>(c.second)].size())) {
      return false;
    }
    const char ch = map[static_cast<std::size_t>(c.second)][static_cast<std::size_t>(c.first)];
    return std::string(".+<>^vEX").find(ch) != std::string::npos;
  };
  auto one_way_allows = [&](Cell from, Cell to) {
    const char f = map[static_cast<std::size_t>(from.second)][static_cast<std::size_t>(from.first)];
    const char t = map[static_cast<std::size_t>(to.second)][static_cast<std::size_t>(to.first)];
    const int dx = to.first - from.first;
    const int dy = to.second - from.second;
    auto arrow_of = [](int x, int y) { return x == 1 ? '>' : x == -1 ? '<' : y == 1 ? 'v' : '^'; };
    auto against = [](int x, int y) { return x == 1 ? '<' : x == -1 ? '>' : y == 1 ? '^' : 'v'; };
    if (std::string("<>^v").find(f) != std::string::npos && f != arrow_of(dx, dy)) return false;
    if (t == against(dx, dy)) return false;
    if (f == 'X' || t == 'E') return false;
    return true;
  };
  long current_t = -1;
  std::map<long, Cell> before;  // positions at the end of the previous tick, road only
  auto check_tick = [&](long t) {
    // Vertex and swap conflicts on the road, capacity of every station.
    std::map<Cell, long> now;
    std::map<std::string, int> inside;
    std::size_t in_yard = 0;
    for (const auto& [id, v] : vehicles) {
      if (v.status == "exited") continue;
      const bool on_road = v.has_cell && (v.status == "driving" || v.status == "at_gate" ||
                                          (v.status == "stranded" && v.station.empty()));
      if (on_road) {
        auto [it, fresh] = now.emplace(v.cell, id);
        if (!fresh)
          violate("t=" + std::to_string(t) + ": vehicles " + std::to_string(it->second) + " and " + std::to_string(id) +
                  " share a cell");
      }
      const bool in_bay = v.status == "in_station" || v.status == "parked" || v.status == "failed_inspection" ||
                          (v.status == "stranded" && !v.station.empty());
      if (in_bay) ++inside[v.station];
      if (on_road || in_bay) ++in_yard;
    }
    report.peak_in_yard = std::max(report.peak_in_yard, in_yard);
    for (const auto& [cell, id] : now) {
      auto prev = before.find(id);
      if (prev == before.end() || prev->second == cell) continue;
      auto other = now.find(prev->second);
      if (other == now.end()) continue;
      auto other_prev = before.find(other->second);
      if (other_prev != before.end() && other_prev->second == cell) {
        violate("t=" + std::to_string(t) + ": vehicles " + std::to_string(id) + " and " +
                std::to_string(other->second) + " swap cells");
      }
    }
    for (const auto& [name, count] : inside) {
      if (count > stations[name].capacity) {
        violate("t=" + std::to_string(t) + ": station " + name + " holds " + std::to_string(count) + " > capacity");
      }
    }
    before.clear();
    for (const auto& [cell, id] : now) before[id] = cell;
  };

  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    const std::string type = j.at("type");
    if (type == "header") {
      header = true;
      for (const auto& row : j.at("yard").at("map")) map.push_back(row.get<std::string>());
      for (const auto& s : j.at("yard").at("stations")) {
        StationInfo info;
        info.kind = s.at("kind");
        info.capacity = s.at("capacity");
        info.gate = {s.at("gate")[0], s.at("gate")[1]};
        info.exit = {s.at("exit")[0], s.at("exit")[1]};
        stations[s.at("name")] = info;
      }
      continue;
    }
    if (!header) {
      violate("first line is not a header");
      header = true;
    }
    const long t = j.contains("t") ? j.at("t").get<long>() : -1;
    if (t < current_t) violate("time goes back at t=" + std::to_string(t));
    if (t > current_t) {
      if (current_t >= 0) check_tick(current_t);
      current_t = t;
    }
    if (type == "vehicle") {
      const long id = j.at("v");
      auto& v = vehicles[id];
      const bool fresh = v.status.empty();
      const std::string status = j.at("status");
      const bool has_cell = !j.at("cell").is_null();
      const Cell cell = has_cell ? Cell{j.at("cell")[0], j.at("cell")[1]} : Cell{-1, -1};
      const std::string station = j.at("station").is_null() ? "" : j.at("station").get<std::string>();
      // A stranded vehicle stays where it was: on the road (no station), in a bay, or outside.
      const bool road_now =
          has_cell && (status == "driving" || status == "at_gate" || (status == "stranded" && station.empty()));
      const bool road_before = v.has_cell && (v.status == "driving" || v.status == "at_gate" ||
                                              (v.status == "stranded" && v.station.empty()));
      const bool inside_now = status == "in_station" || status == "parked" || status == "failed_inspection" ||
                              (status == "stranded" && !station.empty());
      const bool inside_before = v.status == "in_station" || v.status == "parked" || v.status == "failed_inspection";
      const std::string where = "t=" + std::to_string(t) + " v=" + std::to_string(id) + ": ";
      if (fresh) {
        ++report.vehicles;
        if (status != "waiting_outside" && !(status == "stranded" && !has_cell) &&
            !(road_now && map[static_cast<std::size_t>(cell.second)][static_cast<std::size_t>(cell.first)] == 'E')) {
          violate(where + "first appears as " + status + " away from the entrance");
        }
      } else if (road_before && road_now) {
        const int d = std::abs(cell.first - v.cell.first) + std::abs(cell.second - v.cell.second);
        if (d > 1) violate(where + "jumped more than one cell");
        if (d == 1 && (!drivable(cell) || !one_way_allows(v.cell, cell))) violate(where + "illegal move");
      } else if (road_before && inside_now) {
        if (stations[station].gate != v.cell) violate(where + "entered " + station + " not from its gate");
      } else if (inside_before && inside_now && v.station != station) {
        violate(where + "moved from " + v.station + " to " + station + " without the road");
      } else if (inside_before && road_now) {
        if (stations[v.station].exit != cell) violate(where + "left " + v.station + " not to its exit cell");
      } else if (v.status == "waiting_outside" && road_now) {
        if (map[static_cast<std::size_t>(cell.second)][static_cast<std::size_t>(cell.first)] != 'E') {
          violate(where + "entered the yard away from the entrance");
        }
      } else if (status == "exited") {
        if (!road_before ||
            map[static_cast<std::size_t>(v.cell.second)][static_cast<std::size_t>(v.cell.first)] != 'X') {
          violate(where + "exited away from the exit");
        }
        for (const char* kind : {"charging", "inspection", "cleaning", "loading"}) {
          if (v.ended.count(kind) == 0U) violate(where + "exited without ending " + kind);
        }
        ++report.exited;
      }
      v.has_cell = has_cell;
      v.cell = cell;
      v.status = status;
      v.station = station;
      v.last_t = t;
    } else if (type == "task") {
      const long id = j.at("v");
      auto& v = vehicles[id];
      const std::string kind = j.at("kind");
      const std::string event = j.at("event");
      if (event == "start") {
        if (kind == "loading") {
          for (const char* need : {"charging", "inspection", "cleaning"}) {
            if (v.ended.count(need) == 0U) {
              violate("t=" + std::to_string(t) + " v=" + std::to_string(id) + ": loading before " + need);
            }
          }
        }
        v.running.insert(kind);
      } else {
        if (v.running.erase(kind) == 0U) violate("t=" + std::to_string(t) + ": task end without start");
        v.ended.insert(kind);
      }
    } else if (type == "end") {
      report.result = j.at("result");
      report.end_tick = t;
    }
  }
  if (current_t >= 0) check_tick(current_t);
  if (report.result.empty()) violate("no end line");
  return report;
}

}  // namespace yard::test
