#include <catch2/catch.hpp>

#include "yard/config/yard_file.hpp"
#include "yard/config/yard_generator.hpp"

using namespace yard;

TEST_CASE("every generated yard is valid, one-way and two-way, and a seed gives one yard", "[config][generator]") {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    for (bool one_way : {true, false}) {
      config::GeneratorOptions o;
      o.seed = seed;
      o.one_way = one_way;
      INFO("seed " << seed << (one_way ? " one-way" : " two-way"));
      const std::string text = config::generate_yard_text(o, "g");
      const auto yard = config::load_yard_text(text, "g.yaml");  // throws if invalid
      CHECK(text == config::generate_yard_text(o, "g"));
      for (int k = 0; k < core::kStationKindCount; ++k) CHECK(yard.capacity_of(static_cast<core::StationKind>(k)) >= 2);
      CHECK((text.find('>') != std::string::npos) == one_way);
    }
  }
}

TEST_CASE("generator options set what they name", "[config][generator]") {
  config::GeneratorOptions o;
  o.seed = 9;
  o.lanes = 2;
  o.depth = 3;
  o.stations[static_cast<std::size_t>(core::StationKind::charging)] = 4;
  o.capacity[static_cast<std::size_t>(core::StationKind::charging)] = 7;
  o.capacity[static_cast<std::size_t>(core::StationKind::parking)] = 12;
  const auto yard = config::generate_yard(o, "tuned");
  CHECK(yard.stations_of(core::StationKind::charging).size() == 4);
  CHECK(yard.capacity_of(core::StationKind::charging) == 28);
  CHECK(yard.capacity_of(core::StationKind::parking) == 12);
  CHECK(yard.height() == 2 * 3 + 5 + 2 * 2);  // bays, ring and two cross lanes
  CHECK(yard.name() == "tuned");
  config::GeneratorOptions other = o;
  other.seed = 10;
  CHECK(config::generate_yard_text(other, "tuned") != config::generate_yard_text(o, "tuned"));
}

TEST_CASE("generator options out of range are refused, naming the option", "[config][generator]") {
  config::GeneratorOptions o;
  o.depth = 0;
  CHECK_THROWS_WITH(config::generate_yard_text(o, "g"), Catch::Contains("--depth"));
  o = {};
  o.lanes = 9;
  CHECK_THROWS_WITH(config::generate_yard_text(o, "g"), Catch::Contains("--lanes"));
  o = {};
  o.capacity[static_cast<std::size_t>(core::StationKind::loading)] = 1;
  CHECK_THROWS_WITH(config::generate_yard_text(o, "g"), Catch::Contains("--capacity loading"));
  o = {};
  o.stations[static_cast<std::size_t>(core::StationKind::cleaning)] = 9;
  CHECK_THROWS_WITH(config::generate_yard_text(o, "g"), Catch::Contains("--stations cleaning"));
}
