#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "../support/test_yards.hpp"

using namespace yard;
using Catch::Matchers::Contains;

namespace {

std::string yard_file_error(const std::string& text) {
  try {
    (void)config::load_yard_text(text, "bad.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string corridor_with(const std::string& from, const std::string& to) {
  std::string text = test::kCorridorYard;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("presets have exactly the capacities of Table II", "[config][yard]") {
  using core::StationKind;
  struct Expected {
    const char* name;
    int charging, cleaning, inspection, loading, parking;
  };
  for (const auto& e : {Expected{"small", 14, 10, 10, 16, 30}, Expected{"medium", 28, 20, 20, 30, 60},
                        Expected{"large", 42, 40, 40, 68, 90}}) {
    const auto yard = test::preset(e.name);
    INFO(e.name);
    CHECK(yard.name() == e.name);
    CHECK(yard.capacity_of(StationKind::charging) == e.charging);
    CHECK(yard.capacity_of(StationKind::cleaning) == e.cleaning);
    CHECK(yard.capacity_of(StationKind::inspection) == e.inspection);
    CHECK(yard.capacity_of(StationKind::loading) == e.loading);
    CHECK(yard.capacity_of(StationKind::parking) == e.parking);
    for (const auto& s : yard.stations()) CHECK(static_cast<int>(s.bays.size()) == s.capacity);
  }
}

TEST_CASE("yard file errors name file, line and key", "[config][yard]") {
  SECTION("unknown key") {
    const auto e = yard_file_error(corridor_with("stations:", "colour: blue\nstations:"));
    CHECK_THAT(e, Contains("bad.yaml:10: colour: unknown key"));
  }
  SECTION("unknown station key") {
    const auto e = yard_file_error(corridor_with("capacity: 2, gate: [1, 2]", "capacity: 2, bays: 3, gate: [1, 2]"));
    CHECK_THAT(e, Contains("bad.yaml:11: stations[0].bays: unknown key"));
  }
  SECTION("duplicate station name") {
    const auto e = yard_file_error(corridor_with("name: charge-2", "name: charge-1"));
    CHECK_THAT(e, Contains("bad.yaml:16: stations[5].name: duplicate station name [charge-1]"));
  }
  SECTION("capacity differs from the bay count") {
    const auto e = yard_file_error(corridor_with("symbol: W, capacity: 2", "symbol: W, capacity: 3"));
    CHECK_THAT(e, Contains("bad.yaml:13: stations[2].capacity: capacity 3 but the map has 2 bay cells 'W'"));
  }
  SECTION("gate not on a road") {
    const auto e = yard_file_error(corridor_with("gate: [4, 2]", "gate: [3, 1]"));
    CHECK_THAT(e, Contains("stations[1].gate: gate [3, 1] is not on a road"));
  }
  SECTION("unreachable station") {
    // A one-way cell pointing back west cuts every road from the entrance to the east end.
    auto text = corridor_with("E..........X", "E..<.......X");
    text = text.replace(text.find("#..........#"), 12, "#...<......#");
    const auto e = yard_file_error(text);
    CHECK_THAT(e, Contains("unreachable"));
  }
  SECTION("unknown kind") {
    const auto e = yard_file_error(corridor_with("kind: cleaning", "kind: washing"));
    CHECK_THAT(e, Contains("bad.yaml:13: stations[2].kind: unknown kind [washing]"));
  }
  SECTION("missing key") {
    const auto e = yard_file_error(corridor_with(", exit: [8, 4]", ""));
    CHECK_THAT(e, Contains("stations[5].exit: missing"));
  }
  SECTION("YAML syntax") {
    const auto e = yard_file_error("name: [unclosed\nmap: |\n  ##\n");
    CHECK_THAT(e, Contains("bad.yaml:"));
    CHECK_THAT(e, Contains("(syntax)"));
  }
  SECTION("map symbol without a station") {
    const auto e = yard_file_error(corridor_with("#LL#PP#DD###", "#LL#PP#DDZ##"));
    CHECK_THAT(e, Contains("symbol 'Z' (1 cells) names no station"));
  }
  SECTION("a key that is not a name (found by tests/fuzz)") {
    const auto e = yard_file_error(corridor_with("stations:", "[a, b]: 1\nstations:"));
    CHECK_THAT(e, Contains("bad.yaml:10: (key): a key must be a plain name"));
  }
  SECTION("a missing file") {
    CHECK_THROWS_WITH(config::load_yard_file("/nonexistent/yard.yaml"), Contains("cannot open"));
  }
}

TEST_CASE("yard geometry: one-way moves and distances", "[config][yard]") {
  const auto yard = test::preset("small");
  // The top lane is eastbound: east allowed, west not.
  CHECK(yard.can_move(core::Cell{5, 3}, core::Cell{6, 3}));
  CHECK_FALSE(yard.can_move(core::Cell{6, 3}, core::Cell{5, 3}));
  // The entrance only lets vehicles out, the exit only in.
  CHECK_FALSE(yard.can_move(core::Cell{1, 5}, yard.entrance()));
  CHECK(yard.distance_to_exit(yard.index(yard.exit())) == 0);
  CHECK(yard.distance_to_gate(0, yard.index(yard.entrance())) < core::kUnreachable);
  CHECK(yard.hash() == test::preset("small").hash());
  CHECK(yard.hash() != test::preset("medium").hash());
}

TEST_CASE("a folder named like a preset does not hide the preset", "[config][yard]") {
  namespace fs = std::filesystem;
  const fs::path before = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("yard-resolve-" + std::to_string(::getpid()));
  fs::create_directories(dir / "small");
  fs::current_path(dir);
  std::string resolved;
  try {
    resolved = config::resolve_yard_path("small");
  } catch (...) {
    fs::current_path(before);
    fs::remove_all(dir);
    throw;
  }
  fs::current_path(before);
  fs::remove_all(dir);
  CHECK(resolved != "small");
  CHECK(config::load_yard_file(resolved).name() == "small");
}
