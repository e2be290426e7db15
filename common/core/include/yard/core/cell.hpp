#pragma once
/// Grid cells. x is the column and y the row, counted from the top-left of the map, 0-based.

#include <array>
#include <compare>
#include <cstdint>

namespace yard::core {

struct Cell {
  std::int16_t x = -1;
  std::int16_t y = -1;

  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
  /// False for the off-road marker: inside a station bay's queue, outside the yard, exited.
  [[nodiscard]] constexpr bool on_grid() const { return x >= 0 && y >= 0; }
};

/// Marks a position that is not a road cell: waiting outside the entrance, inside a
/// station (the bay is reported separately), or gone.
inline constexpr Cell kOffRoad{-1, -1};

enum class Direction : std::uint8_t { north = 0, east = 1, south = 2, west = 3 };

inline constexpr std::array<Direction, 4> kDirections{Direction::north, Direction::east, Direction::south,
                                                      Direction::west};

inline constexpr Cell step(Cell from, Direction d) {
  switch (d) {
    case Direction::north:
      return Cell{from.x, static_cast<std::int16_t>(from.y - 1)};
    case Direction::east:
      return Cell{static_cast<std::int16_t>(from.x + 1), from.y};
    case Direction::south:
      return Cell{from.x, static_cast<std::int16_t>(from.y + 1)};
    case Direction::west:
      return Cell{static_cast<std::int16_t>(from.x - 1), from.y};
  }
  return from;
}

inline constexpr Direction opposite(Direction d) {
  return static_cast<Direction>((static_cast<int>(d) + 2) % 4);
}

}  // namespace yard::core
