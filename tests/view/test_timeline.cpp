#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_yards.hpp"
#include "yard/sim/run.hpp"
#include "yard/view/api.hpp"
#include "yard/view/terminal.hpp"
#include "yard/view/timeline.hpp"
#include "yard/view/trace_reader.hpp"

using namespace yard;

namespace {

core::Cell at(int x, int y) {
  return core::Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)};
}

/// A finished in-process run of the small yard, its trace in `path`.
sim::RunSummary write_trace(const std::string& path, core::PolicyKind policy, std::uint32_t demand,
                            std::uint64_t seed) {
  sim::RunOptions options;
  options.world.policy = policy;
  options.world.seed = seed;
  options.world.demand = demand;
  std::ofstream out(path);
  options.trace = &out;
  return sim::run_in_process(test::preset("small"), options);
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("yard-view-test-" + name)).string();
}

}  // namespace

TEST_CASE("the timeline gives each vehicle its last change at or before a tick", "[view]") {
  const auto yard = test::preset("small");
  view::Timeline timeline(yard, {});
  const auto& charging = yard.station(yard.station_id("charging-a"));
  timeline.reached(0);
  CHECK(timeline.record(3, {10, yard.entrance(), core::VehicleStatus::driving, core::kNoStation}));
  CHECK(timeline.record(3, {12, charging.gate, core::VehicleStatus::at_gate, yard.station_id("charging-a")}));
  CHECK(timeline.record(3, {13, charging.bays[0], core::VehicleStatus::in_station, yard.station_id("charging-a")}));
  CHECK_FALSE(timeline.record(3, {11, yard.entrance(), core::VehicleStatus::driving, core::kNoStation}));
  CHECK(timeline.record(1, {20, core::kOffRoad, core::VehicleStatus::waiting_outside, core::kNoStation}));
  timeline.reached(30);

  CHECK(timeline.state_at(9).vehicles.empty());
  const auto at_12 = timeline.state_at(12);
  REQUIRE(at_12.vehicles.size() == 1);
  CHECK(at_12.vehicles[0].now.status == core::VehicleStatus::at_gate);
  CHECK(at_12.stations[yard.station_id("charging-a")].occupants.empty());  // the gate is no bay

  const auto at_25 = timeline.state_at(25);
  REQUIRE(at_25.vehicles.size() == 2);
  CHECK(at_25.vehicles[0].vehicle == 1);
  CHECK(at_25.arrivals == 2);
  CHECK(at_25.stations[yard.station_id("charging-a")].occupants == std::vector<core::VehicleId>{3});
  CHECK_THROWS_AS(timeline.state_at(31), std::out_of_range);
  CHECK_THROWS_AS(timeline.state_at(-1), std::out_of_range);
}

TEST_CASE("a failure shows from its tick on, at the cells where it happened", "[view]") {
  const auto yard = test::preset("small");
  view::Timeline timeline(yard, {});
  timeline.reached(0);
  timeline.record(0, {5, at(3, 3), core::VehicleStatus::driving, core::kNoStation});
  timeline.record(0, {8, at(3, 3), core::VehicleStatus::stranded, core::kNoStation});
  timeline.record(1, {8, core::kOffRoad, core::VehicleStatus::stranded, core::kNoStation});
  timeline.finish(8, {"facility_failure", 8, "vehicle 0 stranded at [3, 3]"});
  CHECK_FALSE(timeline.state_at(7).failure);
  const auto end = timeline.state_at(8);
  REQUIRE(end.failure);
  CHECK(end.failure->cause == "vehicle 0 stranded at [3, 3]");
  // The one stranded outside stands for the entrance.
  CHECK(end.failure_cells == std::vector<core::Cell>{at(3, 3), yard.entrance()});
  const auto json = view::state_json(timeline, end);
  CHECK(json["failure"]["result"] == "facility_failure");
  CHECK(json["failure"]["cells"].size() == 2);
}

TEST_CASE("a trace read back gives the run's arrivals, exits and outcome", "[view]") {
  const auto path = temp_path("completed.jsonl");
  const auto summary = write_trace(path, core::PolicyKind::orchestrated, 40, 3);
  const auto timeline = view::read_trace(path);
  REQUIRE(timeline->outcome());
  CHECK(timeline->outcome()->first == summary.end_tick);
  CHECK(timeline->outcome()->second.result == "completed");
  const auto end = timeline->state_at(timeline->newest());
  CHECK(end.arrivals == summary.arrivals);
  CHECK(end.exited == summary.exited);
  CHECK(end.throughput_per_hour > 0.0);
  const auto json = view::state_json(*timeline, end);
  CHECK(json["vehicles"].size() == summary.arrivals);
  CHECK(json["vehicles"][0]["status"] == "exited");
  CHECK(json["vehicles"][0]["cell"].is_null());
  std::filesystem::remove(path);
}

TEST_CASE("the terminal frame draws vehicles over the map", "[view]") {
  const auto yard = test::preset("small");
  view::Timeline timeline(yard, {});
  timeline.reached(0);
  const auto& parking = yard.station(yard.station_id("parking"));
  timeline.record(17, {2, at(5, 3), core::VehicleStatus::driving, core::kNoStation});
  timeline.record(4, {2, parking.bays[1], core::VehicleStatus::parked, yard.station_id("parking")});
  timeline.reached(2);
  const auto rows = view::text_frame(timeline, timeline.state_at(2));
  CHECK(rows[3][5] == '7');
  CHECK(rows[static_cast<std::size_t>(parking.bays[1].y)][static_cast<std::size_t>(parking.bays[1].x)] == '*');
  CHECK(rows[static_cast<std::size_t>(parking.bays[0].y)][static_cast<std::size_t>(parking.bays[0].x)] == 'P');
  CHECK(rows[0][0] == ' ');  // blocked
  REQUIRE(rows.size() > static_cast<std::size_t>(yard.height()));
  CHECK(rows[static_cast<std::size_t>(yard.height())].rfind("tick 2  00:00:04  arrivals 2  exited 0", 0) == 0);
}

TEST_CASE("a trace that cannot be replayed is refused, naming the file and line", "[view]") {
  const auto path = temp_path("whole.jsonl");
  write_trace(path, core::PolicyKind::orchestrated, 10, 5);
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  auto refused = [](const std::string& text, const std::string& expected) {
    const auto bad = temp_path("bad.jsonl");
    std::ofstream(bad) << text;
    INFO(text.substr(0, 80));
    CHECK_THROWS_WITH(view::read_trace(bad), Catch::Contains(expected));
    std::filesystem::remove(bad);
  };
  auto join = [&lines](std::size_t from, std::size_t to) {
    std::string text;
    for (std::size_t i = from; i < to; ++i) text += lines[i] + "\n";
    return text;
  };
  CHECK_THROWS_WITH(view::read_trace(temp_path("absent.jsonl")), Catch::Contains("cannot read trace"));
  refused("", "empty, not a trace");
  refused(join(1, lines.size()), ":1: not a trace");
  refused(join(0, lines.size() - 1), "no end line");
  refused(join(0, lines.size()).substr(0, join(0, lines.size()).size() - 30), "cut short");
  std::string unknown_station = lines[1];
  unknown_station.replace(unknown_station.find("\"station\":"), std::string::npos, "\"station\":\"moon\"}");
  refused(lines[0] + "\n" + unknown_station + "\n", ":2: no station named \"moon\"");
  std::string bad_map = lines[0];
  bad_map.replace(bad_map.find("\"E"), 2, "\"#");
  refused(bad_map + "\n", ":1: the header's yard is not valid");
  std::filesystem::remove(path);
}
