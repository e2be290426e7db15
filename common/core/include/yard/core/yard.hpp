#pragma once
/// The marshaling yard: a grid of 10 m cells with one-way roads, named stations with their
/// bays, gate and exit cells, one entrance and one exit. Immutable after build(); safe to
/// share between threads.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "yard/core/cell.hpp"
#include "yard/core/units.hpp"

namespace yard::core {

enum class StationKind : std::uint8_t { charging = 0, inspection = 1, cleaning = 2, loading = 3, parking = 4 };
inline constexpr int kStationKindCount = 5;

/// Bit set of the four tasks of the circuit (parking is not a task).
using TaskMask = std::uint8_t;
inline constexpr TaskMask kAllTasks = 0x0F;
inline constexpr TaskMask task_bit(StationKind kind) {
  return kind == StationKind::parking ? TaskMask{0} : static_cast<TaskMask>(1U << static_cast<unsigned>(kind));
}

const char* to_string(StationKind kind);
std::optional<StationKind> station_kind_from_string(const std::string& name);

/// Mean task time of a station kind in minutes, the paper's Table I (parking: the dwell).
/// The world draws every duration; planners use only these means.
inline constexpr double mean_service_minutes(StationKind kind) {
  switch (kind) {
    case StationKind::charging:
      return 60.0;
    case StationKind::inspection:
      return 10.0;
    case StationKind::cleaning:
    case StationKind::loading:
      return 20.0;
    case StationKind::parking:
      return 2.0;
  }
  return 0.0;
}

class Yard;
/// Vehicles per hour the bays of `kind` can serve at Table I's mean task time.
double bound_per_hour(const Yard& yard, StationKind kind);
/// The task kind with the lowest bound (ties to the lower kind): the yard's bottleneck.
StationKind bottleneck_kind(const Yard& yard);

using StationId = std::uint16_t;
/// No station: used for "not at/in any station" and "no assignment".
inline constexpr StationId kNoStation = 0xFFFF;
/// Assignment target meaning "drive to the yard exit".
inline constexpr StationId kToExit = 0xFFFE;
/// Most stations a yard may have (isolated vehicles keep a 64-bit set of tried stations).
inline constexpr std::size_t kMaxStations = 64;

enum class CellKind : std::uint8_t { blocked, road, bay, entrance, exit };

struct StationSpec {
  std::string name;
  StationKind kind = StationKind::parking;
  char symbol = '?';
  int capacity = 0;  ///< declared capacity; must equal the number of bay cells
  Cell gate;
  Cell exit;
};

/// What a yard file says, before validation.
struct YardSpec {
  std::string name;
  std::string description;
  std::vector<std::string> map;  ///< rows, top first; legend in docs/yard-format.md
  std::vector<StationSpec> stations;
};

/// One problem found by validation. `key` names the offending entry the way a yard file
/// does ("stations[2].gate", "map"), so a loader can point at the file line.
struct YardIssue {
  std::string key;
  std::string message;
};

class YardError : public std::runtime_error {
 public:
  explicit YardError(std::vector<YardIssue> issues);
  [[nodiscard]] const std::vector<YardIssue>& issues() const { return issues_; }

 private:
  std::vector<YardIssue> issues_;
};

struct Station {
  std::string name;
  StationKind kind;
  char symbol;
  int capacity;
  Cell gate;
  Cell exit;
  std::vector<Cell> bays;  ///< row-major order; a vehicle's bay is an index into this
};

inline constexpr int kUnreachable = std::numeric_limits<int>::max() / 4;

class Yard {
 public:
  /// Validates and builds. Throws YardError listing every problem found.
  static Yard build(const YardSpec& spec);
  /// Every problem of `spec`, empty when it is a valid yard.
  static std::vector<YardIssue> validate(const YardSpec& spec);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& description() const { return description_; }
  [[nodiscard]] const std::vector<std::string>& map() const { return map_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] int cell_count() const { return width_ * height_; }
  [[nodiscard]] bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  [[nodiscard]] int index(Cell c) const { return c.y * width_ + c.x; }
  [[nodiscard]] Cell cell(int index) const {
    return Cell{static_cast<std::int16_t>(index % width_), static_cast<std::int16_t>(index / width_)};
  }
  [[nodiscard]] CellKind kind(Cell c) const {
    return contains(c) ? kinds_[static_cast<std::size_t>(index(c))] : CellKind::blocked;
  }
  /// Road, entrance and exit cells: the cells a vehicle drives on.
  [[nodiscard]] bool drivable(Cell c) const {
    const CellKind k = kind(c);
    return k == CellKind::road || k == CellKind::entrance || k == CellKind::exit;
  }
  /// Cell index reached by leaving `from_index` in direction d, or -1 if that move is not allowed.
  [[nodiscard]] int move(int from_index, Direction d) const {
    return moves_[static_cast<std::size_t>(from_index)][static_cast<std::size_t>(d)];
  }
  [[nodiscard]] bool can_move(Cell from, Cell to) const;

  [[nodiscard]] const std::vector<Station>& stations() const { return stations_; }
  [[nodiscard]] const Station& station(StationId id) const;
  /// Throws std::out_of_range naming the station when there is none of that name.
  [[nodiscard]] StationId station_id(const std::string& name) const;
  [[nodiscard]] std::vector<StationId> stations_of(StationKind kind) const;
  [[nodiscard]] int capacity_of(StationKind kind) const;

  [[nodiscard]] Cell entrance() const { return entrance_; }
  [[nodiscard]] Cell exit() const { return exit_; }

  /// Ticks of driving from cell index `from` to the gate of `station` (0 at the gate),
  /// kUnreachable if the one-way roads do not lead there.
  [[nodiscard]] int distance_to_gate(StationId station, int from) const {
    return gate_distance_[station][static_cast<std::size_t>(from)];
  }
  [[nodiscard]] int distance_to_exit(int from) const { return exit_distance_[static_cast<std::size_t>(from)]; }
  /// Distance field towards a goal cell: the gate of `target`, or the yard exit for kToExit.
  [[nodiscard]] const std::vector<int>& distance_field(StationId target) const {
    return target == kToExit ? exit_distance_ : gate_distance_[target];
  }

  /// Driving part of the mean expected circuit time: entrance, the nearest charging,
  /// inspection, cleaning and loading station in turn, then the exit.
  [[nodiscard]] Tick expected_circuit_travel_ticks() const { return circuit_travel_ticks_; }
  /// Stable 64-bit digest of the map and stations (FNV-1a), carried in RunConfig so that
  /// participants with another yard refuse to run.
  [[nodiscard]] std::uint64_t hash() const { return hash_; }

 private:
  Yard() = default;
  /// Appends every problem of `spec` to `issues`; the laid-out yard once its geometry is
  /// sound (its roads may still be the problem), so that build() lays it out only once.
  static std::optional<Yard> checked_layout(const YardSpec& spec, std::vector<YardIssue>& issues);
  /// Cells, stations with their bays, moves and distance fields of a spec whose geometry
  /// validate() found sound (every bay symbol names a station, one entrance, one exit).
  static Yard lay_out(const YardSpec& spec);
  void build_moves();
  void build_distances();

  std::string name_;
  std::string description_;
  std::vector<std::string> map_;
  int width_ = 0;
  int height_ = 0;
  std::vector<CellKind> kinds_;
  std::vector<std::array<int, 4>> moves_;
  std::vector<Station> stations_;
  Cell entrance_;
  Cell exit_;
  std::vector<std::vector<int>> gate_distance_;
  std::vector<int> exit_distance_;
  Tick circuit_travel_ticks_ = 0;
  std::uint64_t hash_ = 0;
};

}  // namespace yard::core
