#include "yard/sim/experiment.hpp"

#include "experiment_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "yard/config/yard_file.hpp"
#include "yard/config/yard_generator.hpp"
#include "yard/core/orchestrated.hpp"

namespace yard::sim {
namespace fs = std::filesystem;
using files::draw_plots;
using files::runs_csv;
using files::summary_csv;
using files::write_atomically;
namespace {

/// Two-sided 95 % Student t quantile for `df` degrees of freedom.
double t95(std::uint32_t df) {
  static const double table[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201, 2.179,  2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080,
                                 2.074, 2.069,  2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df == 0) return 0.0;
  if (df <= 30) return table[df];
  if (df <= 40) return 2.021;
  if (df <= 60) return 2.000;
  if (df <= 120) return 1.980;
  return 1.960;
}

void mean_ci(const std::vector<double>& xs, double& mean, double& ci) {
  mean = 0;
  ci = 0;
  if (xs.empty()) return;
  for (double x : xs) mean += x;
  mean /= static_cast<double>(xs.size());
  if (xs.size() < 2) return;
  double ss = 0;
  for (double x : xs) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(xs.size() - 1));
  ci = t95(static_cast<std::uint32_t>(xs.size() - 1)) * sd / std::sqrt(static_cast<double>(xs.size()));
}

}  // namespace

std::vector<ExperimentCell> paper_grid() {
  return {{"small", "small", {60, 80, 100}, ""},
          {"medium", "medium", {80, 160, 225}, ""},
          {"large", "large", {160, 225, 340}, ""}};
}

std::vector<ConfigurationSummary> summarize(const std::vector<RunSummary>& runs) {
  std::vector<ConfigurationSummary> rows;
  std::map<std::tuple<std::string, std::uint32_t, core::PolicyKind>, std::vector<const RunSummary*>> groups;
  std::vector<std::tuple<std::string, std::uint32_t, core::PolicyKind>> order;
  for (const auto& r : runs) {
    const auto key = std::make_tuple(r.yard, r.demand, r.policy);
    if (groups.find(key) == groups.end()) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) {
    ConfigurationSummary c;
    std::tie(c.yard, c.demand, c.policy) = key;
    std::vector<double> window, drain, time, distance;
    for (const RunSummary* r : groups[key]) {
      ++c.runs;
      c.collisions += r->collisions;
      if (r->result != RunResult::completed) {
        ++c.failures;
        if (r->result == RunResult::gridlock) ++c.gridlocks;
        continue;
      }
      window.push_back(r->throughput_window);
      drain.push_back(r->throughput_drain);
      time.push_back(r->mean_time_in_yard_s);
      distance.push_back(r->distance_m);
    }
    double unused = 0;
    mean_ci(window, c.throughput_window_mean, c.throughput_window_ci95);
    mean_ci(drain, c.throughput_drain_mean, c.throughput_drain_ci95);
    mean_ci(time, c.time_in_yard_s, unused);
    mean_ci(distance, c.distance_m, unused);
    rows.push_back(c);
  }
  return rows;
}

std::vector<ExperimentCell> generated_cells(std::uint32_t count) {
  std::vector<ExperimentCell> cells;
  for (std::uint32_t seed = 1; seed <= count; ++seed) {
    config::GeneratorOptions options;
    options.seed = seed;
    ExperimentCell cell;
    cell.yard_name = "generated-" + std::to_string(seed);
    cell.yard_text = config::generate_yard_text(options, cell.yard_name);
    const auto yard = config::load_yard_text(cell.yard_text, cell.yard_name);
    const double window_hours = core::seconds_from_ticks(core::kWindowTicks) / 3600.0;
    const double bound = core::bound_per_hour(yard, core::bottleneck_kind(yard)) * window_hours;
    for (double share : {0.5, 0.9, 1.5}) {
      cell.demands.push_back(std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(share * bound))));
    }
    cells.push_back(std::move(cell));
  }
  return cells;
}

namespace {

struct Job {
  std::size_t yard;
  std::uint32_t demand;
  core::PolicyKind policy;
  std::uint64_t seed;
};

/// Every run of the grid, in the order of runs.csv: yard, demand, policy, seed.
std::vector<Job> grid_jobs(const std::vector<ExperimentCell>& cells, const ExperimentOptions& options) {
  std::vector<Job> jobs;
  for (std::size_t y = 0; y < cells.size(); ++y) {
    for (std::uint32_t demand : cells[y].demands) {
      for (core::PolicyKind policy : options.policies) {
        for (std::uint64_t seed = 1; seed <= options.seeds; ++seed) jobs.push_back({y, demand, policy, seed});
      }
    }
  }
  return jobs;
}

/// What makes two grids the same: their yards (by content), demands, policies, seeds and
/// policy parameters.
nlohmann::ordered_json grid_json(const std::vector<ExperimentCell>& cells,
                                 const std::vector<std::unique_ptr<core::Yard>>& yards,
                                 const ExperimentOptions& options) {
  nlohmann::ordered_json grid;
  for (std::size_t y = 0; y < cells.size(); ++y) {
    grid["yards"].push_back({{"name", yards[y]->name()}, {"hash", yards[y]->hash()}, {"demands", cells[y].demands}});
  }
  for (auto policy : options.policies) grid["policies"].push_back(core::to_string(policy));
  grid["seeds"] = options.seeds;
  grid["policy_hash"] = core::parameters_hash(options.parameters);
  if (options.model != core::Model::yardmesh) grid["model"] = core::to_string(options.model);
  if (options.task_times != TaskTimeChoices{}) {
    grid["charge_max_minutes"] = options.task_times.charge_max_minutes;
    grid["parking_dwell_minutes"] = options.task_times.parking_dwell_minutes;
  }
  return grid;
}

constexpr const char* kShardFormat = "yardmesh experiment shard 1";

/// The fields of a run that runs.csv and summary.csv use; JSON keeps every double exact.
nlohmann::ordered_json run_record(std::size_t job, const RunSummary& r) {
  return {{"job", job},
          {"yard", r.yard},
          {"demand", r.demand},
          {"policy", core::to_string(r.policy)},
          {"seed", r.seed},
          {"result", to_string(r.result)},
          {"failure_tick", r.failure_tick},
          {"arrivals", r.arrivals},
          {"exited", r.exited},
          {"exited_in_window", r.exited_in_window},
          {"throughput_window", r.throughput_window},
          {"throughput_drain", r.throughput_drain},
          {"mean_time_in_yard_s", r.mean_time_in_yard_s},
          {"distance_m", r.distance_m},
          {"collisions", r.collisions},
          {"capacity_violations", r.capacity_violations},
          {"illegal_moves", r.illegal_moves},
          {"failed_inspections", r.failed_inspections},
          {"waited_outside", r.waited_outside},
          {"replans", r.replans},
          {"cause", r.cause}};
}

RunResult result_named(const std::string& name) {
  for (auto r : {RunResult::completed, RunResult::facility_failure, RunResult::gridlock}) {
    if (name == to_string(r)) return r;
  }
  throw std::runtime_error("unknown result [" + name + "]");
}

RunSummary run_from_record(const nlohmann::json& j) {
  RunSummary r;
  r.yard = j.at("yard").get<std::string>();
  r.demand = j.at("demand").get<std::uint32_t>();
  const auto policy = core::policy_from_string(j.at("policy").get<std::string>());
  if (!policy) throw std::runtime_error("unknown policy [" + j.at("policy").get<std::string>() + "]");
  r.policy = *policy;
  r.seed = j.at("seed").get<std::uint64_t>();
  r.result = result_named(j.at("result").get<std::string>());
  r.failure_tick = j.at("failure_tick").get<core::Tick>();
  r.arrivals = j.at("arrivals").get<std::uint32_t>();
  r.exited = j.at("exited").get<std::uint32_t>();
  r.exited_in_window = j.at("exited_in_window").get<std::uint32_t>();
  r.throughput_window = j.at("throughput_window").get<double>();
  r.throughput_drain = j.at("throughput_drain").get<double>();
  r.mean_time_in_yard_s = j.at("mean_time_in_yard_s").get<double>();
  r.distance_m = j.at("distance_m").get<double>();
  r.collisions = j.at("collisions").get<std::uint32_t>();
  r.capacity_violations = j.at("capacity_violations").get<std::uint32_t>();
  r.illegal_moves = j.at("illegal_moves").get<std::uint32_t>();
  r.failed_inspections = j.at("failed_inspections").get<std::uint32_t>();
  r.waited_outside = j.at("waited_outside").get<std::uint32_t>();
  r.replans = j.at("replans").get<std::uint64_t>();
  r.cause = j.at("cause").get<std::string>();
  return r;
}

/// The grid's result files: runs.csv, summary.csv and, when asked, the plots.
void write_results(const fs::path& dir, const std::vector<RunSummary>& results, bool plots) {
  const auto rows = summarize(results);
  write_atomically(dir / "runs.csv", runs_csv(results));
  write_atomically(dir / "summary.csv", summary_csv(rows));
  if (plots) draw_plots(dir, rows);
}

/// Runs `jobs[i]` for every i of `selected` over the option's worker threads; false if
/// interrupted.
bool run_jobs(const std::vector<Job>& jobs, const std::vector<std::size_t>& selected,
              const std::vector<std::unique_ptr<core::Yard>>& yards, const ExperimentOptions& options,
              std::vector<RunSummary>& results) {
  results.assign(selected.size(), RunSummary{});
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress;
  std::exception_ptr error;
  auto worker = [&] {
    while (true) {
      if (options.interrupted != nullptr && options.interrupted->load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= selected.size()) return;
      const Job& job = jobs[selected[i]];
      RunOptions run;
      run.world.demand = job.demand;
      run.world.policy = job.policy;
      run.world.model = options.model;
      run.world.seed = job.seed;
      run.orchestrated = options.parameters;
      run.world.task_times = options.task_times;
      try {
        results[i] = run_in_process(*yards[job.yard], run);
      } catch (...) {
        std::lock_guard lock(progress);
        if (!error) error = std::current_exception();
        next = selected.size();
        return;
      }
      const std::size_t finished = ++done;
      if (!options.quiet) {
        std::lock_guard lock(progress);
        std::cerr << "[" << finished << "/" << selected.size() << "] " << results[i].yard << " " << job.demand << " "
                  << core::to_string(job.policy) << " seed " << job.seed << ": " << to_string(results[i].result) << ", "
                  << std::fixed << std::setprecision(2) << results[i].throughput_window << " veh/h\n";
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < std::max(1U, options.jobs); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return done.load() == selected.size();
}

}  // namespace

bool run_experiment(const ExperimentOptions& options) {
  const auto& shard = options.shard;
  if (shard.count == 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                                ": the index must be below the count");
  }
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);
  const auto cells = options.yards.empty() ? paper_grid() : options.yards;
  std::vector<std::unique_ptr<core::Yard>> yards;
  for (const auto& cell : cells) {
    yards.push_back(std::make_unique<core::Yard>(cell.yard_text.empty()
                                                     ? config::load_yard_file(config::resolve_yard_path(cell.yard_path))
                                                     : config::load_yard_text(cell.yard_text, cell.yard_name)));
  }
  const auto jobs = grid_jobs(cells, options);
  std::vector<std::size_t> selected;
  for (std::size_t j = shard.index; j < jobs.size(); j += shard.count) selected.push_back(j);
  std::vector<RunSummary> results;
  // A signal during the last runs still means stop: nothing is written.
  if (!run_jobs(jobs, selected, yards, options, results)) return false;
  if (options.interrupted != nullptr && options.interrupted->load()) return false;
  if (shard.count == 1) {
    write_results(dir, results, options.plots);
    return true;
  }
  nlohmann::ordered_json manifest;
  manifest["format"] = kShardFormat;
  manifest["grid"] = grid_json(cells, yards, options);
  manifest["jobs"] = jobs.size();
  manifest["shard"] = shard.index;
  manifest["of"] = shard.count;
  manifest["runs"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < selected.size(); ++i) manifest["runs"].push_back(run_record(selected[i], results[i]));
  write_results(dir, results, false);
  write_atomically(dir / "shard.json", manifest.dump() + "\n");
  return true;
}

namespace {

nlohmann::json read_shard(const fs::path& dir) {
  const fs::path path = dir / "shard.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": no shard here (a shard still running, or killed, has none)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kShardFormat) {
    throw std::runtime_error(path.string() + ": not a shard of yardsim experiment --shard");
  }
  return j;
}

}  // namespace

void merge_experiment(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool plots) {
  if (shard_dirs.empty()) throw std::runtime_error("no shard folders to merge");
  std::vector<nlohmann::json> shards;
  for (const auto& d : shard_dirs) shards.push_back(read_shard(d));
  const auto& first = shards.front();
  const auto count = first.at("of").get<std::uint32_t>();
  const auto total = first.at("jobs").get<std::size_t>();
  std::vector<std::string> owner(count);
  std::vector<RunSummary> results(total);
  std::vector<bool> filled(total, false);
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const auto& shard = shards[s];
    const std::string& where = shard_dirs[s];
    if (shard.at("grid") != first.at("grid") || shard.at("of") != first.at("of") ||
        shard.at("jobs") != first.at("jobs")) {
      throw std::runtime_error(where + " is a shard of another grid than " + shard_dirs.front());
    }
    const auto index = shard.at("shard").get<std::uint32_t>();
    if (index >= count)
      throw std::runtime_error(where + ": shard " + std::to_string(index) + " of " + std::to_string(count));
    if (!owner[index].empty()) {
      throw std::runtime_error("shard " + std::to_string(index) + " of " + std::to_string(count) + " is in both " +
                               owner[index] + " and " + where);
    }
    owner[index] = where;
    for (const auto& record : shard.at("runs")) {
      const auto job = record.at("job").get<std::size_t>();
      if (job >= total || job % count != index)
        throw std::runtime_error(where + ": run " + std::to_string(job) + " is not this shard's");
      results[job] = run_from_record(record);
      filled[job] = true;
    }
  }
  for (std::uint32_t i = 0; i < count; ++i) {
    if (owner[i].empty()) {
      throw std::runtime_error("shard " + std::to_string(i) + " of " + std::to_string(count) + " is missing");
    }
  }
  for (std::size_t job = 0; job < total; ++job) {
    if (!filled[job]) throw std::runtime_error(owner[job % count] + ": run " + std::to_string(job) + " is missing");
  }
  const fs::path dir(out_dir);
  fs::create_directories(dir);
  write_results(dir, results, plots);
}

}  // namespace yard::sim
