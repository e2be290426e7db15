#include "yard/config/yard_generator.hpp"

#include <algorithm>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "yard/config/yard_file.hpp"

namespace yard::config {
namespace {

/// Bay symbols: any character the map legend does not use.
constexpr std::string_view kSymbols = "ABCDFGHIJKLMNOPQRSTUWYZabcdefghijklmnopqrstuwxyz0123456789";

struct PlannedStation {
  core::StationKind kind;
  int capacity;
  int columns;  ///< width of its bay block
  bool top;     ///< along the ring's top side (else its bottom)
  int x = 0;    ///< leftmost column of its block
  char symbol = '?';
  std::string name;
};

/// A uniform integer in [low, high] from the generator's own stream: the standard
/// distributions differ between library implementations, so the draw is written out.
int draw(std::mt19937_64& random, int low, int high) {
  const auto span = static_cast<std::uint64_t>(high - low + 1);
  return low + static_cast<int>(random() % span);
}

void check(const GeneratorOptions& o) {
  if (o.depth < 1 || o.depth > 4) throw std::invalid_argument("--depth: " + std::to_string(o.depth) + " not in [1, 4]");
  if (o.lanes < -1 || o.lanes > 4)
    throw std::invalid_argument("--lanes: " + std::to_string(o.lanes) + " not in [0, 4]");
  for (int k = 0; k < core::kStationKindCount; ++k) {
    const auto kind = std::string(core::to_string(static_cast<core::StationKind>(k)));
    if (o.stations[static_cast<std::size_t>(k)] < 0 || o.stations[static_cast<std::size_t>(k)] > 8) {
      throw std::invalid_argument("--stations " + kind + ": not in [1, 8]");
    }
    const int c = o.capacity[static_cast<std::size_t>(k)];
    if (c != 0 && (c < 2 || c > 40)) throw std::invalid_argument("--capacity " + kind + ": not in [2, 40]");
  }
}

std::vector<PlannedStation> plan_stations(const GeneratorOptions& o, std::mt19937_64& random) {
  static constexpr std::array<std::array<int, 2>, core::kStationKindCount> kCount{
      {{1, 3}, {1, 2}, {1, 2}, {1, 2}, {1, 1}}};
  static constexpr std::array<std::array<int, 2>, core::kStationKindCount> kCapacity{
      {{3, 8}, {2, 6}, {2, 6}, {2, 6}, {4, 16}}};
  std::vector<PlannedStation> planned;
  for (int k = 0; k < core::kStationKindCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const int count = o.stations[i] > 0 ? o.stations[i] : draw(random, kCount[i][0], kCount[i][1]);
    for (int n = 0; n < count; ++n) {
      const int capacity = o.capacity[i] > 0 ? o.capacity[i] : draw(random, kCapacity[i][0], kCapacity[i][1]);
      const int columns = std::max(2, (capacity + o.depth - 1) / o.depth);
      planned.push_back({static_cast<core::StationKind>(k), capacity, columns, false, 0, '?', ""});
    }
  }
  for (std::size_t i = planned.size(); i > 1; --i) {  // Fisher-Yates with the draw above
    std::swap(planned[i - 1], planned[static_cast<std::size_t>(draw(random, 0, static_cast<int>(i) - 1))]);
  }
  return planned;
}

/// Puts each station on the side that is shorter so far, left to right; returns the width
/// of the longer side.
int place_along_sides(std::vector<PlannedStation>& planned) {
  int top = 3;
  int bottom = 3;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    auto& s = planned[i];
    s.top = top <= bottom;
    int& at = s.top ? top : bottom;
    s.x = at;
    at += s.columns + 1;
    s.symbol = kSymbols[i];
  }
  return std::max(top, bottom);
}

void name_stations(std::vector<PlannedStation>& planned) {
  std::array<int, core::kStationKindCount> seen{};
  for (auto& s : planned) {
    const int n = ++seen[static_cast<std::size_t>(s.kind)];
    s.name = std::string(core::to_string(s.kind)) + "-" + std::to_string(n);
  }
}

}  // namespace

std::string generate_yard_text(const GeneratorOptions& o, const std::string& name) {
  check(o);
  std::mt19937_64 random(o.seed * 0x9E3779B97F4A7C15ULL + 1);
  const int lanes = o.lanes >= 0 ? o.lanes : draw(random, 0, 2);
  auto planned = plan_stations(o, random);
  if (planned.size() > kSymbols.size()) throw std::invalid_argument("--stations: more stations than symbols");
  const int width = place_along_sides(planned) + 2;  // the right column and the border
  name_stations(planned);
  const int top = o.depth + 1;               // row of the ring's top side
  const int bottom = top + 2 * (lanes + 1);  // row of its bottom side
  const int height = bottom + o.depth + 2;
  const int right = width - 2;  // column of the ring's right side
  std::vector<std::string> map(static_cast<std::size_t>(height), std::string(static_cast<std::size_t>(width), '#'));
  auto at = [&](int x, int y) -> char& { return map[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)]; };
  const char east = o.one_way ? '>' : '.';
  const char west = o.one_way ? '<' : '.';
  const char north = o.one_way ? '^' : '.';
  const char south = o.one_way ? 'v' : '.';
  for (int x = 1; x < right; ++x) at(x, top) = east;
  for (int x = 2; x <= right; ++x) at(x, bottom) = west;
  for (int y = top + 1; y <= bottom; ++y) at(1, y) = north;
  for (int y = top; y < bottom; ++y) at(right, y) = south;
  for (int lane = 1; lane <= lanes; ++lane) {
    for (int x = 2; x < right; ++x) at(x, top + 2 * lane) = east;
    at(1, top + 2 * lane) = '.';  // a junction: on north, or off east into the lane
  }
  at(0, top + 1) = 'E';
  at(width - 1, top + 1) = 'X';
  at(right, top + 1) = '.';  // the way out east into the exit, still no way back north
  std::ostringstream stations;
  for (const auto& s : planned) {
    const int road = s.top ? top : bottom;
    const int step = s.top ? -1 : 1;  // from the road outward
    for (int b = 0; b < s.capacity; ++b) at(s.x + b % s.columns, road + step * (1 + b / s.columns)) = s.symbol;
    // Along the top the ring runs east, along the bottom west: the gate comes first.
    const int gate = s.top || !o.one_way ? s.x : s.x + s.columns - 1;
    const int exit = s.top || !o.one_way ? s.x + s.columns - 1 : s.x;
    stations << "  - {name: " << s.name << ", kind: " << core::to_string(s.kind) << ", symbol: " << s.symbol
             << ", capacity: " << s.capacity << ", gate: [" << gate << ", " << road << "], exit: [" << exit << ", "
             << road << "]}\n";
  }
  std::ostringstream text;
  text << "# Generated by yardsim yard generate --seed " << o.seed << " (docs/yard-format.md).\n"
       << "name: " << name << "\n"
       << "description: \"generated: " << (o.one_way ? "one-way" : "two-way") << " ring, " << lanes
       << " cross lane(s), " << planned.size() << " stations\"\n"
       << "map: |\n";
  for (const auto& row : map) text << "  " << row << "\n";
  text << "stations:\n" << stations.str();
  const std::string yaml = text.str();
  (void)load_yard_text(yaml, name);  // a yard that does not load is a bug here, never the caller's
  return yaml;
}

core::Yard generate_yard(const GeneratorOptions& options, const std::string& name) {
  return load_yard_text(generate_yard_text(options, name), name);
}

}  // namespace yard::config
