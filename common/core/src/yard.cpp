#include "yard/core/yard.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "yard/core/hash.hpp"

namespace yard::core {
namespace {

constexpr std::string_view kReservedSymbols = "#.+<>^vEX";

std::optional<Direction> arrow(char c) {
  switch (c) {
    case '^':
      return Direction::north;
    case '>':
      return Direction::east;
    case 'v':
      return Direction::south;
    case '<':
      return Direction::west;
    default:
      return std::nullopt;
  }
}

bool is_road_symbol(char c) {
  return c == '.' || c == '+' || arrow(c).has_value();
}

std::string where(Cell c) {
  std::ostringstream out;
  out << '[' << c.x << ", " << c.y << ']';
  return out.str();
}

std::string join_issues(const std::vector<YardIssue>& issues) {
  std::string text = "invalid yard:";
  for (const auto& issue : issues) text += "\n  " + issue.key + ": " + issue.message;
  return text;
}

}  // namespace

YardError::YardError(std::vector<YardIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

const char* to_string(StationKind kind) {
  switch (kind) {
    case StationKind::charging:
      return "charging";
    case StationKind::inspection:
      return "inspection";
    case StationKind::cleaning:
      return "cleaning";
    case StationKind::loading:
      return "loading";
    case StationKind::parking:
      return "parking";
  }
  return "?";
}

std::optional<StationKind> station_kind_from_string(const std::string& name) {
  for (int k = 0; k < kStationKindCount; ++k) {
    const auto kind = static_cast<StationKind>(k);
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

bool Yard::can_move(Cell from, Cell to) const {
  if (!contains(from) || !contains(to)) return false;
  for (Direction d : kDirections) {
    if (step(from, d) == to) return move(index(from), d) == index(to);
  }
  return false;
}

const Station& Yard::station(StationId id) const {
  if (id >= stations_.size()) {
    throw std::out_of_range("[yard::core::Yard::station] no station with id [" + std::to_string(id) + "]");
  }
  return stations_[id];
}

StationId Yard::station_id(const std::string& name) const {
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    if (stations_[i].name == name) return static_cast<StationId>(i);
  }
  throw std::out_of_range("[yard::core::Yard::station_id] no station named [" + name + "]");
}

std::vector<StationId> Yard::stations_of(StationKind kind) const {
  std::vector<StationId> ids;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    if (stations_[i].kind == kind) ids.push_back(static_cast<StationId>(i));
  }
  return ids;
}

double bound_per_hour(const Yard& yard, StationKind kind) {
  return yard.capacity_of(kind) * 60.0 / mean_service_minutes(kind);
}

StationKind bottleneck_kind(const Yard& yard) {
  StationKind best = StationKind::charging;
  for (StationKind kind : {StationKind::inspection, StationKind::cleaning, StationKind::loading}) {
    if (bound_per_hour(yard, kind) < bound_per_hour(yard, best)) best = kind;
  }
  return best;
}

int Yard::capacity_of(StationKind kind) const {
  int total = 0;
  for (const auto& s : stations_) {
    if (s.kind == kind) total += s.capacity;
  }
  return total;
}

namespace {

using AddIssue = std::function<void(std::string key, std::string message)>;

/// What the map says before any station is read.
struct MapCensus {
  std::size_t width = 0;
  std::map<char, int> symbol_cells;  ///< bay symbol -> number of cells
};

MapCensus check_map(const YardSpec& spec, const AddIssue& add) {
  MapCensus census;
  census.width = spec.map.front().size();
  int entrances = 0;
  int exits = 0;
  for (std::size_t y = 0; y < spec.map.size(); ++y) {
    const auto& row = spec.map[y];
    if (row.size() != census.width) {
      add("map", "row " + std::to_string(y) + " has " + std::to_string(row.size()) + " cells, row 0 has " +
                     std::to_string(census.width));
    }
    for (char c : row) {
      if (c == 'E')
        ++entrances;
      else if (c == 'X')
        ++exits;
      else if (c != '#' && !is_road_symbol(c))
        ++census.symbol_cells[c];
    }
  }
  if (census.width == 0) add("map", "the map has empty rows");
  if (census.width > 4000 || spec.map.size() > 4000) add("map", "the map is larger than 4000 x 4000 cells");
  if (entrances != 1) add("map", "needs exactly one entrance 'E', found " + std::to_string(entrances));
  if (exits != 1) add("map", "needs exactly one exit 'X', found " + std::to_string(exits));
  return census;
}

/// Names, symbols, capacities against bay cells, and gates and exits on a road beside their
/// own bays, each lane cell used once; then that every bay symbol and every kind has a station.
void check_stations(const YardSpec& spec, const MapCensus& census, const AddIssue& add) {
  if (spec.stations.size() > kMaxStations) add("stations", "at most " + std::to_string(kMaxStations) + " stations");
  auto at = [&](Cell c) -> char {
    if (c.y < 0 || c.x < 0 || static_cast<std::size_t>(c.y) >= spec.map.size()) return '#';
    const auto& row = spec.map[static_cast<std::size_t>(c.y)];
    return static_cast<std::size_t>(c.x) < row.size() ? row[static_cast<std::size_t>(c.x)] : '#';
  };
  std::set<std::string> names;
  std::set<char> symbols;
  std::map<std::pair<int, int>, std::string> lane_cells;
  std::set<int> kinds_present;
  for (std::size_t i = 0; i < spec.stations.size(); ++i) {
    const auto& s = spec.stations[i];
    const std::string key = "stations[" + std::to_string(i) + "]";
    if (s.name.empty()) add(key + ".name", "a station needs a name");
    if (!names.insert(s.name).second) add(key + ".name", "duplicate station name [" + s.name + "]");
    if (kReservedSymbols.find(s.symbol) != std::string_view::npos || s.symbol <= ' ') {
      add(key + ".symbol", std::string("symbol '") + s.symbol + "' is reserved by the map legend");
    } else if (!symbols.insert(s.symbol).second) {
      add(key + ".symbol", std::string("symbol '") + s.symbol + "' is used by another station");
    }
    kinds_present.insert(static_cast<int>(s.kind));
    const auto bay_cells = census.symbol_cells.find(s.symbol);
    const int bays = bay_cells != census.symbol_cells.end() ? bay_cells->second : 0;
    if (s.capacity <= 0) add(key + ".capacity", "capacity must be positive, got " + std::to_string(s.capacity));
    if (bays != s.capacity) {
      add(key + ".capacity", "capacity " + std::to_string(s.capacity) + " but the map has " + std::to_string(bays) +
                                 " bay cells '" + std::string(1, s.symbol) + "'");
    }
    auto check_lane_cell = [&](Cell c, const std::string& field) {
      const char here = at(c);
      if (!is_road_symbol(here)) {
        add(key + "." + field, field + " " + where(c) + " is not on a road (map has '" + std::string(1, here) + "')");
        return;
      }
      bool touches_bay = false;
      for (Direction d : kDirections) touches_bay = touches_bay || at(step(c, d)) == s.symbol;
      if (!touches_bay) add(key + "." + field, field + " " + where(c) + " does not touch a bay of the station");
      auto [it, fresh] = lane_cells.emplace(std::make_pair(c.x, c.y), s.name + "." + field);
      if (!fresh) add(key + "." + field, field + " " + where(c) + " is already " + it->second);
    };
    check_lane_cell(s.gate, "gate");
    check_lane_cell(s.exit, "exit");
  }
  for (const auto& [symbol, count] : census.symbol_cells) {
    if (symbols.count(symbol) == 0U) {
      add("map", std::string("symbol '") + symbol + "' (" + std::to_string(count) + " cells) names no station");
    }
  }
  for (int k = 0; k < kStationKindCount; ++k) {
    if (kinds_present.count(k) == 0U) {
      add("stations", std::string("no ") + to_string(static_cast<StationKind>(k)) + " station");
    }
  }
}

/// That the one-way roads lead from the entrance to every gate, and from every station's
/// exit to every gate and to the yard exit.
void check_reachability(const Yard& yard, const AddIssue& add) {
  const int entrance = yard.index(yard.entrance());
  const auto& stations = yard.stations();
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const auto& s = stations[i];
    const std::string key = "stations[" + std::to_string(i) + "]";
    if (yard.distance_to_gate(static_cast<StationId>(i), entrance) >= kUnreachable) {
      add(key + ".gate", "station [" + s.name + "] is unreachable: no road leads from the entrance to its gate");
    }
    const int exit_index = yard.index(s.exit);
    if (yard.distance_to_exit(exit_index) >= kUnreachable) {
      add(key + ".exit", "from the exit of [" + s.name + "] no road leads to the yard exit");
    }
    for (std::size_t j = 0; j < stations.size(); ++j) {
      if (yard.distance_to_gate(static_cast<StationId>(j), exit_index) >= kUnreachable) {
        add(key + ".exit", "from the exit of [" + s.name + "] no road leads to the gate of [" + stations[j].name + "]");
      }
    }
  }
}

/// Driving ticks of the mean circuit: the nearest station of each task kind in the order of
/// the paper's list, loading last; entering and leaving a station take one tick each.
Tick circuit_travel(const Yard& yard) {
  int at = yard.index(yard.entrance());
  Tick travel = 0;
  for (StationKind kind :
       {StationKind::charging, StationKind::inspection, StationKind::cleaning, StationKind::loading}) {
    int best = kUnreachable;
    StationId chosen = kNoStation;
    for (StationId id : yard.stations_of(kind)) {
      const int d = yard.distance_to_gate(id, at);
      if (d < best) {
        best = d;
        chosen = id;
      }
    }
    travel += best + 2;
    at = yard.index(yard.station(chosen).exit);
  }
  return travel + yard.distance_to_exit(at) + 1;
}

std::uint64_t content_hash(const Yard& yard) {
  Fnv1a h;
  h.text(yard.name());
  for (const auto& row : yard.map()) h.text(row);
  for (const auto& s : yard.stations()) {
    h.text(s.name);
    h.value(s.kind);
    h.value(s.capacity);
    h.value(s.gate.x);
    h.value(s.gate.y);
    h.value(s.exit.x);
    h.value(s.exit.y);
  }
  return h.digest();
}

}  // namespace

std::vector<YardIssue> Yard::validate(const YardSpec& spec) {
  std::vector<YardIssue> issues;
  checked_layout(spec, issues);
  return issues;
}

Yard Yard::build(const YardSpec& spec) {
  std::vector<YardIssue> issues;
  auto yard = checked_layout(spec, issues);
  if (!issues.empty()) throw YardError(std::move(issues));
  yard->circuit_travel_ticks_ = circuit_travel(*yard);
  yard->hash_ = content_hash(*yard);
  return std::move(*yard);
}

std::optional<Yard> Yard::checked_layout(const YardSpec& spec, std::vector<YardIssue>& issues) {
  const AddIssue add = [&](std::string key, std::string message) {
    issues.push_back({std::move(key), std::move(message)});
  };
  if (spec.name.empty()) add("name", "a yard needs a name");
  if (spec.map.empty()) {
    add("map", "the map is empty");
    return std::nullopt;
  }
  const MapCensus census = check_map(spec, add);
  check_stations(spec, census, add);
  // Roads are only worth following once the geometry is sound.
  if (!issues.empty()) return std::nullopt;
  Yard yard = lay_out(spec);
  check_reachability(yard, add);
  return yard;
}

Yard Yard::lay_out(const YardSpec& spec) {
  Yard yard;
  yard.name_ = spec.name;
  yard.description_ = spec.description;
  yard.map_ = spec.map;
  yard.width_ = static_cast<int>(spec.map.front().size());
  yard.height_ = static_cast<int>(spec.map.size());
  yard.kinds_.assign(static_cast<std::size_t>(yard.width_ * yard.height_), CellKind::blocked);
  std::map<char, std::size_t> station_of_symbol;
  for (std::size_t i = 0; i < spec.stations.size(); ++i) {
    const auto& s = spec.stations[i];
    yard.stations_.push_back(Station{s.name, s.kind, s.symbol, s.capacity, s.gate, s.exit, {}});
    station_of_symbol[s.symbol] = i;
  }
  for (int y = 0; y < yard.height_; ++y) {
    for (int x = 0; x < yard.width_; ++x) {
      const char c = spec.map[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      const Cell here{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)};
      auto& kind = yard.kinds_[static_cast<std::size_t>(yard.index(here))];
      if (c == 'E') {
        kind = CellKind::entrance;
        yard.entrance_ = here;
      } else if (c == 'X') {
        kind = CellKind::exit;
        yard.exit_ = here;
      } else if (is_road_symbol(c)) {
        kind = CellKind::road;
      } else if (c != '#') {
        kind = CellKind::bay;
        yard.stations_[station_of_symbol.at(c)].bays.push_back(here);
      }
    }
  }
  yard.build_moves();
  yard.build_distances();
  return yard;
}

void Yard::build_moves() {
  moves_.assign(static_cast<std::size_t>(cell_count()), {-1, -1, -1, -1});
  for (int i = 0; i < cell_count(); ++i) {
    const Cell from = cell(i);
    if (!drivable(from) || kind(from) == CellKind::exit) continue;  // the exit is a sink
    const char from_symbol = map_[static_cast<std::size_t>(from.y)][static_cast<std::size_t>(from.x)];
    const auto from_arrow = arrow(from_symbol);
    for (Direction d : kDirections) {
      if (from_arrow && *from_arrow != d) continue;
      const Cell to = step(from, d);
      if (!drivable(to) || kind(to) == CellKind::entrance) continue;  // the entrance is a source
      const auto to_arrow = arrow(map_[static_cast<std::size_t>(to.y)][static_cast<std::size_t>(to.x)]);
      if (to_arrow && *to_arrow == opposite(d)) continue;  // would drive against a one-way cell
      moves_[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)] = index(to);
    }
  }
}

void Yard::build_distances() {
  // Reverse breadth-first search from each goal over the one-way move graph.
  std::vector<std::vector<int>> incoming(static_cast<std::size_t>(cell_count()));
  for (int i = 0; i < cell_count(); ++i) {
    for (int to : moves_[static_cast<std::size_t>(i)]) {
      if (to >= 0) incoming[static_cast<std::size_t>(to)].push_back(i);
    }
  }
  auto field_to = [&](Cell goal) {
    std::vector<int> dist(static_cast<std::size_t>(cell_count()), kUnreachable);
    if (!contains(goal) || !drivable(goal)) return dist;
    std::deque<int> queue{index(goal)};
    dist[static_cast<std::size_t>(index(goal))] = 0;
    while (!queue.empty()) {
      const int at = queue.front();
      queue.pop_front();
      for (int from : incoming[static_cast<std::size_t>(at)]) {
        if (dist[static_cast<std::size_t>(from)] == kUnreachable) {
          dist[static_cast<std::size_t>(from)] = dist[static_cast<std::size_t>(at)] + 1;
          queue.push_back(from);
        }
      }
    }
    return dist;
  };
  gate_distance_.clear();
  for (const auto& s : stations_) gate_distance_.push_back(field_to(s.gate));
  exit_distance_ = field_to(exit_);
}

}  // namespace yard::core
