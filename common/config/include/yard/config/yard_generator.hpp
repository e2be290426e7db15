#pragma once
/// Generated yards, so that no policy is tuned to the three presets: a ring road (clockwise
/// one-way, or two-way) with optional cross lanes, the stations' bay blocks along its top and
/// bottom, the entrance on the left and the exit on the right. Every yard it makes is valid
/// (loaded back through load_yard_text before it is returned). Pure: the same options give
/// the same yard on every machine.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "yard/core/yard.hpp"

namespace yard::config {

struct GeneratorOptions {
  std::uint64_t seed = 1;  ///< draws every choice the options below leave open
  bool one_way = true;     ///< a clockwise one-way ring; false: every road two-way
  int lanes = -1;          ///< cross lanes between the ring's two long sides; -1: drawn (0-2)
  int depth = 2;           ///< rows of bays in each station's block, 1-4
  /// Stations of each kind (by core::StationKind), 0 = drawn (1-3 for charging, 1-2 else,
  /// 1 for parking).
  std::array<int, core::kStationKindCount> stations{};
  /// Bays of each station of a kind, 0 = drawn (charging 3-8, inspection, cleaning and
  /// loading 2-6, parking 4-16); at least 2.
  std::array<int, core::kStationKindCount> capacity{};
};

/// The yard file text (YAML) of the generated yard, named `name`. Throws
/// std::invalid_argument naming the option for options out of range.
std::string generate_yard_text(const GeneratorOptions& options, const std::string& name);

/// The generated yard itself.
core::Yard generate_yard(const GeneratorOptions& options, const std::string& name);

}  // namespace yard::config
