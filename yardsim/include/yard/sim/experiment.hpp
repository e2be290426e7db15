#pragma once
/// The paper's experiment: yards x demand levels x policies x seeds over worker threads,
/// with runs.csv, summary.csv and the Fig. 2 / Fig. 3 plots. Files appear atomically.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "yard/sim/run.hpp"
#include "yard/sim/world.hpp"

namespace yard::sim {

struct ExperimentCell {
  std::string yard_path;
  std::string yard_name;
  std::vector<std::uint32_t> demands;
  std::string yard_text;  ///< the yard file's text itself (a generated yard); then no path
};

/// Cells of `count` generated yards (config::generate_yard, seeds 1..count, named
/// generated-SEED), each at a light, a medium and an overloaded demand: 0.5, 0.9 and 1.5
/// times what its bottleneck serves in the window.
std::vector<ExperimentCell> generated_cells(std::uint32_t count);

/// One deterministic share of a grid: the runs whose index in the grid's order (yard, demand,
/// policy, seed) leaves `index` over `count`. A shard writes its own runs.csv and summary.csv
/// and a shard.json that merge_experiment joins with the others' into the files of one run.
struct Shard {
  std::uint32_t index = 0;
  std::uint32_t count = 1;  ///< 1: the whole grid, no shard.json
};

struct ExperimentOptions {
  std::string out_dir;
  Shard shard;
  std::vector<ExperimentCell> yards;  ///< default: the paper's three presets and demands
  std::vector<core::PolicyKind> policies{core::PolicyKind::isolated, core::PolicyKind::orchestrated,
                                         core::PolicyKind::orchestrated_metered, core::PolicyKind::adaptive};
  core::Model model = core::Model::yardmesh;  ///< of every run
  std::uint32_t seeds = 30;                   ///< seeds 1..seeds
  core::OrchestratedConfig parameters;        ///< policy parameters of every run (--policy-file)
  TaskTimeChoices task_times;                 ///< the world's task time choices of every run
  unsigned jobs = 2;
  bool plots = true;
  bool quiet = false;
  const std::atomic<bool>* interrupted = nullptr;  ///< set from a signal handler to stop early
};

/// The paper's grid: small 60/80/100, medium 80/160/225, large 160/225/340.
std::vector<ExperimentCell> paper_grid();

struct ConfigurationSummary {
  std::string yard;
  std::uint32_t demand = 0;
  core::PolicyKind policy = core::PolicyKind::orchestrated;
  std::uint32_t runs = 0;
  std::uint32_t failures = 0;  ///< facility failures and gridlocks
  std::uint32_t gridlocks = 0;
  double throughput_window_mean = 0, throughput_window_ci95 = 0;
  double throughput_drain_mean = 0, throughput_drain_ci95 = 0;
  double time_in_yard_s = 0, distance_m = 0;
  std::uint64_t collisions = 0;
};

std::vector<ConfigurationSummary> summarize(const std::vector<RunSummary>& runs);

/// Runs the grid (or its shard) and writes the files. Returns false if interrupted (nothing
/// complete written).
bool run_experiment(const ExperimentOptions& options);

/// Joins the shard.json of every folder in `shard_dirs` into `out_dir`'s runs.csv, summary.csv
/// and plots, byte for byte what the unsharded grid writes. Throws std::runtime_error naming
/// the folder when a shard is missing, given twice, of another grid or incomplete.
void merge_experiment(const std::string& out_dir, const std::vector<std::string>& shard_dirs, bool plots);

/// Joins the summary.csv files of several experiments (other policies, seeds counted alike)
/// into `out_dir`'s summary.csv, its rows grouped by yard and demand in the order first met
/// and by policy within, and the plots over all of them. Throws std::runtime_error naming the
/// file and line for a file that is not a summary.csv or a configuration given twice.
void combine_summaries(const std::string& out_dir, const std::vector<std::string>& summary_files, bool plots);

}  // namespace yard::sim
