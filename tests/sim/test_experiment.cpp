#include <unistd.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "yard/sim/experiment.hpp"

using namespace yard;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

sim::ExperimentOptions small_grid(const fs::path& out, std::uint32_t index, std::uint32_t count) {
  sim::ExperimentOptions options;
  options.out_dir = out.string();
  // Light demands: what these cases prove is in the files, not in the load.
  options.yards = {{"small", "small", {10, 20}, ""}};
  options.policies = {core::PolicyKind::isolated, core::PolicyKind::orchestrated};
  options.seeds = 2;
  options.jobs = 1;
  options.plots = false;
  options.quiet = true;
  options.shard = {index, count};
  return options;
}

}  // namespace

TEST_CASE("shards of a grid merge into exactly the files of the whole grid", "[sim][experiment]") {
  const fs::path dir = fs::temp_directory_path() / "yard-test-shards";
  fs::remove_all(dir);
  REQUIRE(sim::run_experiment(small_grid(dir / "whole", 0, 1)));
  std::vector<std::string> shards;
  for (std::uint32_t i = 0; i < 3; ++i) {
    shards.push_back((dir / ("shard-" + std::to_string(i))).string());
    REQUIRE(sim::run_experiment(small_grid(shards.back(), i, 3)));
    CHECK(fs::exists(fs::path(shards.back()) / "shard.json"));
  }
  CHECK_FALSE(fs::exists(dir / "whole" / "shard.json"));
  // Shard i of 3 holds the runs whose index leaves i: 8 runs make 3, 3 and 2.
  const auto rows = [](const std::string& csv) { return std::count(csv.begin(), csv.end(), '\n') - 1; };
  CHECK(rows(contents(fs::path(shards[2]) / "runs.csv")) == 2);
  sim::merge_experiment((dir / "merged").string(), {shards[2], shards[0], shards[1]}, false);
  for (const char* file : {"runs.csv", "summary.csv"}) {
    INFO(file);
    CHECK(contents(dir / "merged" / file) == contents(dir / "whole" / file));
  }
  CHECK_THROWS_WITH(sim::merge_experiment((dir / "bad").string(), {shards[0], shards[1]}, false),
                    Catch::Contains("shard 2 of 3 is missing"));
  CHECK_THROWS_WITH(sim::merge_experiment((dir / "bad").string(), {shards[0], shards[0], shards[1], shards[2]}, false),
                    Catch::Contains("is in both"));
  CHECK_THROWS_WITH(sim::merge_experiment((dir / "bad").string(), {shards[0], (dir / "whole").string()}, false),
                    Catch::Contains("no shard here"));
  auto other = small_grid(dir / "other", 1, 3);
  other.seeds = 3;
  REQUIRE(sim::run_experiment(other));
  CHECK_THROWS_WITH(
      sim::merge_experiment((dir / "bad").string(), {shards[0], (dir / "other").string(), shards[2]}, false),
      Catch::Contains("another grid"));
  CHECK_THROWS_AS(sim::run_experiment(small_grid(dir / "x", 3, 3)), std::invalid_argument);
  fs::remove_all(dir);
}

TEST_CASE("summaries of experiments of other policies combine into one table", "[sim][experiment]") {
  const fs::path dir = fs::temp_directory_path() / ("yard-combine-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  auto both = small_grid(dir / "both", 0, 1);
  REQUIRE(sim::run_experiment(both));
  auto isolated = small_grid(dir / "isolated", 0, 1);
  isolated.policies = {core::PolicyKind::isolated};
  REQUIRE(sim::run_experiment(isolated));
  auto orchestrated = small_grid(dir / "orchestrated", 0, 1);
  orchestrated.policies = {core::PolicyKind::orchestrated};
  REQUIRE(sim::run_experiment(orchestrated));
  // Either order of the files gives the table the whole grid wrote.
  sim::combine_summaries((dir / "joined").string(),
                         {(dir / "orchestrated/summary.csv").string(), (dir / "isolated/summary.csv").string()}, false);
  CHECK(contents(dir / "joined/summary.csv") == contents(dir / "both/summary.csv"));
  CHECK_THROWS_WITH(
      sim::combine_summaries((dir / "twice").string(),
                             {(dir / "both/summary.csv").string(), (dir / "isolated/summary.csv").string()}, false),
      Catch::Matchers::Contains("small 10 isolated is in"));
  std::ofstream((dir / "bad.csv").string()) << "yard,demand\nsmall,40\n";
  CHECK_THROWS_WITH(sim::combine_summaries((dir / "bad").string(), {(dir / "bad.csv").string()}, false),
                    Catch::Matchers::Contains("bad.csv:1: not a summary.csv"));
  fs::remove_all(dir);
}
