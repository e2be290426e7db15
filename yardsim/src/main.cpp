// yardsim: the world of the marshaling yard, the in-process run and the experiment runner.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <thread>

#include "sizing_commands.hpp"
#include "yard/config/policy_file.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/config/yard_generator.hpp"
#include "yard/process/participant.hpp"
#include "yard/sim/experiment.hpp"
#include "yard/sim/run.hpp"
#include "yard/transport/builtin.hpp"
#include "yard/transport/registry.hpp"

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) {
  g_interrupted = true;
}  // only sets a flag

using yard::cli::parse_model;
using yard::cli::parse_policy;

void print_yard(const yard::core::Yard& y) {
  std::cout << "yard " << y.name() << ": " << y.width() << " x " << y.height() << " cells of 10 m\n";
  if (!y.description().empty()) std::cout << y.description() << "\n";
  std::cout << "\n";
  for (const auto& row : y.map()) std::cout << "  " << row << "\n";
  std::cout << "\nstations:\n";
  for (const auto& s : y.stations()) {
    std::cout << "  " << s.name << " (" << yard::core::to_string(s.kind) << ", '" << s.symbol << "'): capacity "
              << s.capacity << ", gate [" << s.gate.x << ", " << s.gate.y << "], exit [" << s.exit.x << ", " << s.exit.y
              << "]\n";
  }
  std::cout << "\ncapacity by kind:";
  for (int k = 0; k < yard::core::kStationKindCount; ++k) {
    const auto kind = static_cast<yard::core::StationKind>(k);
    std::cout << " " << yard::core::to_string(kind) << " " << y.capacity_of(kind);
  }
  std::cout << "\nentrance [" << y.entrance().x << ", " << y.entrance().y << "], exit [" << y.exit().x << ", "
            << y.exit().y << "], mean circuit travel " << y.expected_circuit_travel_ticks() << " ticks\n";
}

/// The world's task time choices (docs/model.md, "Sensitivity"), for run and experiment.
void add_task_time_options(CLI::App& command, yard::sim::TaskTimeChoices& t) {
  command.add_option("--charge-max", t.charge_max_minutes, "charge needs truncated to [0, MIN] minutes")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10'000.0));
  command.add_option("--parking-dwell", t.parking_dwell_minutes, "mean parking dwell, minutes")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10'000.0));
}

/// `yardsim run`: one scenario, its summary on stdout.
struct RunArgs {
  std::string yard;
  std::uint32_t demand = 60;
  double window_minutes = yard::core::seconds_from_ticks(yard::core::kWindowTicks) / 60.0;
  std::string policy = "orchestrated";
  std::string model = "yardmesh";
  std::uint64_t seed = 1;
  std::string trace_path;
  std::string policy_file;
  bool json = false;
  bool no_drain = false;
  std::string transport = "inproc";
  int domain = 0;
  std::string profile;
  std::string security;
  int external = 0;
  bool open_roster = false;
  std::string progress;
  bool print_arrivals = false;
  int start_timeout_s = 60;
  int tick_timeout_s = 30;
  double pace = 0.0;
  double stop_after_s = 5.0;
  yard::transport::FaultPlan faults;
  yard::sim::TaskTimeChoices task_times;
  CLI::App* command = nullptr;
};

void add_run_command(CLI::App& app, RunArgs& a) {
  auto* run = app.add_subcommand("run", "run one five-hour scenario (with drain) and print its summary");
  a.command = run;
  run->add_option("--yard", a.yard, "yard file or preset name (small, medium, large)")->required();
  run->add_option("--demand", a.demand, "expected arrivals in the arrival window")->check(CLI::Range(1U, 100000U));
  run->add_option("--window", a.window_minutes,
                  "minutes of the arrival window (the paper's peak period is 300); arrivals come at the rate "
                  "demand / window")
      ->check(CLI::Range(1.0, 6000.0));
  run->add_option("--policy", a.policy, "isolated, orchestrated, orchestrated-metered or adaptive");
  run->add_option("--model", a.model,
                  "yardmesh (default), or paper: the paper read literally where yardmesh chose (docs/model.md); "
                  "paper defines isolated and orchestrated only")
      ->capture_default_str();
  run->add_option("--seed", a.seed, "seed of every random draw of the run");
  run->add_option("--trace", a.trace_path, "write the JSON-lines trace to this file");
  run->add_option("--policy-file", a.policy_file, "policy parameters (YAML, docs/policy-file.md)")
      ->envname("YARD_POLICY_FILE");
  run->add_flag("--json", a.json, "print the summary as one JSON object");
  run->add_flag("--no-drain", a.no_drain, "stop at the end of the window instead of draining the yard");
  add_task_time_options(*run, a.task_times);
  run->add_option("--transport", a.transport,
                  "bus backend: inproc, or cyclonedds / fastdds (all participants in this process, over DDS)")
      ->envname("YARD_TRANSPORT");
  run->add_option("--domain", a.domain, "DDS domain id")->envname("YARD_DDS_DOMAIN")->check(CLI::Range(0, 232));
  run->add_option("--profile", a.profile, "DDS XML profile (deploy/dds/)")->envname("YARD_DDS_PROFILE");
  run->add_option("--security", a.security,
                  "DDS Security: the yard's PKI folder (deploy/security/make-pki.sh); yardsim is its identity "
                  "world, in-process stations and vehicles stations and host-0; every participant must use the "
                  "same vendor")
      ->envname("YARD_DDS_SECURITY");
  run->add_option("--external", a.external,
                  "stations and vehicle agents are this many other processes (yard-station, yard-agent); "
                  "0 runs them in this process")
      ->check(CLI::Range(0, 1000));
  run->add_flag("--open-roster", a.open_roster,
                "vehicle agents join during the run, each before its vehicle arrives, and leave after it "
                "(one yard-agent --vehicle V each); --external counts the processes there from the start");
  run->add_option("--progress", a.progress, "write the tick about to open to this file as the run goes");
  run->add_flag("--print-arrivals", a.print_arrivals,
                "print the run's arrivals (vehicle id and tick, one a line) and exit without running");
  run->add_option("--start-timeout", a.start_timeout_s,
                  "seconds for every participant to join (open roster: for each arrival's host too)")
      ->check(CLI::PositiveNumber);
  run->add_option("--pace", a.pace, "pace ticks at this many times real time (1 = 2.236 s a tick); 0 = unpaced")
      ->check(CLI::Range(0.0, 1e6));
  run->add_option("--tick-timeout", a.tick_timeout_s, "seconds a tick may take before the run fails")
      ->check(CLI::PositiveNumber);
  run->add_option("--stop-after", a.stop_after_s,
                  "paced runs: seconds a vehicle's state may be late before it is declared stopped (its agent "
                  "gone) and held as an obstacle until its host comes back, instead of failing the run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  yard::process::add_fault_options(*run, a.faults);
}

yard::sim::RunOptions run_options(RunArgs& a) {
  yard::process::finish_fault_options(a.faults);
  yard::transport::register_builtin_transports();
  (void)yard::transport::transport_features(a.transport);  // an unknown name lists the known ones
  if (a.external > 0 && !yard::transport::transport_features(a.transport).crosses_processes) {
    throw std::runtime_error("--external needs a transport that reaches other processes, not [" + a.transport + "]");
  }
  yard::sim::RunOptions options;
  options.world.demand = a.demand;
  options.world.policy = parse_policy(a.policy);
  options.world.model = parse_model(a.model, {options.world.policy});
  options.world.seed = a.seed;
  options.world.drain = !a.no_drain;
  options.world.task_times = a.task_times;
  if (!a.policy_file.empty()) {
    options.orchestrated = yard::config::load_policy_file(a.policy_file);
    yard::config::check_parameters_apply(options.world.policy, options.orchestrated, a.policy_file);
  }
  if (a.command->count("--window") > 0) {
    options.world.window_ticks = yard::core::ticks_from_seconds(a.window_minutes * 60.0);
  }
  options.transport = a.transport;
  options.bus.domain_id = a.domain;
  options.bus.profile = a.profile;
  options.bus.faults = a.faults;
  if (!a.security.empty() && a.transport == "inproc") {
    throw std::runtime_error("--security secures DDS participants; choose --transport cyclonedds or fastdds");
  }
  if (!a.security.empty() && a.transport == "cyclonedds" && a.external == 0) {
    // Observed with Cyclone DDS 0.10.2: the second and later secured participants of a process
    // are refused writers that their own permissions grant and the first's do not.
    throw std::runtime_error(
        "--security over cyclonedds needs one participant per process: Cyclone DDS 0.10 checks the writers of "
        "every secured participant of a process against the first one's permissions; run the stations and "
        "agents as processes (--external N, or deploy/run-local.sh --security DIR)");
  }
  options.security = a.security;
  options.external_participants = a.external;
  options.world.open_roster = a.open_roster;
  options.progress_path = a.progress;
  options.start_timeout = std::chrono::seconds(a.start_timeout_s);
  options.tick_timeout = std::chrono::seconds(a.tick_timeout_s);
  options.pace = a.pace;
  options.stop_after = std::chrono::milliseconds(static_cast<std::int64_t>(a.stop_after_s * 1000.0));
  options.on_incident = [](const std::string& line) { std::cerr << "yardsim: " << line << "\n"; };
  if (a.transport != "inproc") {
    // The same description every process logs: profile, domain and QoS of its participant.
    options.on_transport = [](const std::string& text) { std::cerr << "yardsim: " << text << "\n"; };
  }
  return options;
}

/// Runs the scenario; the trace appears under its name only once complete.
int run_command(RunArgs& a) {
  yard::sim::RunOptions options = run_options(a);
  if (a.print_arrivals) {
    for (const auto& arrival : yard::sim::arrival_schedule(options.world)) {
      std::cout << arrival.vehicle << " " << arrival.tick << "\n";
    }
    return 0;
  }
  const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(a.yard));
  std::ofstream trace;
  const std::string partial = a.trace_path + ".partial";
  if (!a.trace_path.empty()) {
    trace.open(partial, std::ios::binary | std::ios::trunc);
    if (!trace) throw std::runtime_error("cannot write trace file " + partial);
    options.trace = &trace;
  }
  yard::sim::RunSummary summary;
  try {
    summary = yard::sim::run_in_process(yard, options);
  } catch (...) {
    if (!a.trace_path.empty()) std::filesystem::remove(partial);
    throw;
  }
  if (!a.trace_path.empty()) {
    trace.close();
    std::filesystem::rename(partial, a.trace_path);
  }
  if (a.json)
    std::cout << yard::sim::to_json(summary).dump() << "\n";
  else
    yard::sim::print_text(std::cout, summary);
  return 0;
}

/// `yardsim experiment`: the paper's grid (or the yards and demands named), CSV and plots.
struct ExperimentArgs {
  std::string out_dir;
  std::uint32_t seeds = 30;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::vector<std::string> yards;
  std::vector<std::string> policies;
  std::string model = "yardmesh";
  std::vector<std::uint32_t> demands;
  std::string policy_file;
  bool no_plots = false;
  bool quiet = false;
  std::string shard;
  bool merge = false;
  std::vector<std::string> merge_dirs;
  bool combine = false;
  std::vector<std::string> combine_files;
  yard::sim::TaskTimeChoices task_times;
};

void add_experiment_command(CLI::App& app, ExperimentArgs& a) {
  auto* experiment = app.add_subcommand("experiment", "run the paper's grid and write CSV files and plots");
  experiment->add_option("--out", a.out_dir, "output directory (required)");
  experiment->add_option("--shard", a.shard,
                         "run share I of N of the grid (0-based), into --out with a shard.json for merge");
  auto* merge =
      experiment->add_subcommand("merge", "join the shards' folders into the files one run of the grid writes");
  merge->add_option("--out", a.out_dir, "output directory")->required();
  merge->add_option("shards", a.merge_dirs, "the shards' --out folders")->required();
  merge->add_flag("--no-plots", a.no_plots, "write the CSV files only");
  merge->callback([&a] { a.merge = true; });
  auto* combine = experiment->add_subcommand(
      "combine", "join the summary.csv files of experiments of other policies or yards, with plots over them all");
  combine->add_option("--out", a.out_dir, "output directory")->required();
  combine->add_option("summaries", a.combine_files, "summary.csv files")->required();
  combine->add_flag("--no-plots", a.no_plots, "write summary.csv only");
  combine->callback([&a] { a.combine = true; });
  experiment->add_option("--seeds", a.seeds, "seeds 1..N per configuration")->check(CLI::Range(1U, 100000U));
  experiment->add_option("--jobs", a.jobs, "worker threads")->check(CLI::Range(1U, 256U));
  experiment->add_option("--yards", a.yards,
                         "presets, yard files or generated:N (N generated yards; default: small medium large)");
  experiment->add_option("--policies", a.policies,
                         "policies (default: isolated orchestrated orchestrated-metered adaptive; under "
                         "--model paper: isolated orchestrated)");
  experiment->add_option("--model", a.model, "yardmesh (default) or paper (docs/model.md), for every run")
      ->capture_default_str();
  experiment->add_option("--demands", a.demands, "demand levels for yards that are not presets, or to override");
  experiment->add_option("--policy-file", a.policy_file, "policy parameters of every run (YAML, docs/policy-file.md)")
      ->envname("YARD_POLICY_FILE");
  experiment->add_flag("--no-plots", a.no_plots, "write the CSV files only");
  add_task_time_options(*experiment, a.task_times);
  experiment->add_flag("--quiet", a.quiet, "no progress on stderr");
}

/// The grid's cells: the presets' own demands unless --demands overrides them; generated:N
/// is N generated yards, each at demands from its own bound.
std::vector<yard::sim::ExperimentCell> experiment_cells(const ExperimentArgs& a) {
  std::vector<yard::sim::ExperimentCell> cells;
  const auto grid = yard::sim::paper_grid();
  for (const auto& name : a.yards) {
    if (name.rfind("generated:", 0) == 0) {
      std::uint32_t count = 0;
      try {
        count = static_cast<std::uint32_t>(std::stoul(name.substr(10)));
      } catch (const std::exception&) {
      }
      if (count < 1 || count > 10000) throw CLI::ValidationError("--yards", "generated:N needs N in [1, 10000]");
      for (auto& cell : yard::sim::generated_cells(count)) {
        if (!a.demands.empty()) cell.demands = a.demands;
        cells.push_back(std::move(cell));
      }
      continue;
    }
    yard::sim::ExperimentCell cell{name, name, a.demands, ""};
    for (const auto& preset : grid) {
      if (preset.yard_name == name && a.demands.empty()) cell = preset;
    }
    if (cell.demands.empty()) {
      throw CLI::ValidationError("--demands", "yard [" + name + "] is not a preset: give --demands");
    }
    cells.push_back(cell);
  }
  if (a.yards.empty() && !a.demands.empty()) {
    for (auto cell : grid) {
      cell.demands = a.demands;
      cells.push_back(cell);
    }
  }
  return cells;
}

/// "I/N" of --shard.
yard::sim::Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  yard::sim::Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    shard.index = static_cast<std::uint32_t>(std::stoul(text.substr(0, slash)));
    shard.count = static_cast<std::uint32_t>(std::stoul(text.substr(slash + 1)));
  } catch (const std::exception&) {
    throw CLI::ValidationError("--shard", "expected I/N, got [" + text + "]");
  }
  if (shard.count < 1 || shard.index >= shard.count) {
    throw CLI::ValidationError("--shard", "I/N needs 0 <= I < N, got [" + text + "]");
  }
  return shard;
}

int experiment_command(const ExperimentArgs& a) {
  if (a.combine) {
    yard::sim::combine_summaries(a.out_dir, a.combine_files, !a.no_plots);
    if (!a.quiet)
      std::cerr << "yardsim: combined " << a.combine_files.size() << " summaries into " << a.out_dir << "\n";
    return 0;
  }
  if (a.merge) {
    yard::sim::merge_experiment(a.out_dir, a.merge_dirs, !a.no_plots);
    if (!a.quiet) std::cerr << "yardsim: merged " << a.merge_dirs.size() << " shards into " << a.out_dir << "\n";
    return 0;
  }
  if (a.out_dir.empty()) throw CLI::ValidationError("--out", "yardsim experiment needs --out DIR");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  yard::sim::ExperimentOptions options;
  options.out_dir = a.out_dir;
  options.seeds = a.seeds;
  options.jobs = a.jobs;
  options.plots = !a.no_plots;
  options.quiet = a.quiet;
  options.interrupted = &g_interrupted;
  options.task_times = a.task_times;
  if (!a.shard.empty()) options.shard = parse_shard(a.shard);
  if (!a.policy_file.empty()) options.parameters = yard::config::load_policy_file(a.policy_file);
  if (!a.policies.empty()) {
    options.policies.clear();
    for (const auto& p : a.policies) options.policies.push_back(parse_policy(p));
  } else if (a.model == yard::core::to_string(yard::core::Model::paper)) {
    options.policies = {yard::core::PolicyKind::isolated, yard::core::PolicyKind::orchestrated};
  }
  options.model = parse_model(a.model, options.policies);
  for (const auto policy : options.policies) {
    yard::config::check_parameters_apply(policy, options.parameters, a.policy_file);
  }
  for (auto& cell : experiment_cells(a)) options.yards.push_back(std::move(cell));
  if (!yard::sim::run_experiment(options)) {
    std::cerr << "yardsim: interrupted; no result file was written\n";
    return 130;
  }
  if (!a.quiet && options.shard.count > 1) {
    std::cerr << "yardsim: wrote shard " << a.shard << " to " << a.out_dir << " (runs.csv, summary.csv, shard.json)\n";
  } else if (!a.quiet) {
    std::cerr << "yardsim: wrote " << a.out_dir << "/runs.csv, summary.csv and plots\n";
  }
  return 0;
}

/// `yardsim yard generate`: a generated yard file on stdout (or --out).
struct GenerateArgs {
  yard::config::GeneratorOptions options;
  bool two_way = false;
  std::vector<std::string> stations;
  std::vector<std::string> capacity;
  std::string name;
  std::string out;
};

void add_generate_command(CLI::App& yard_cmd, GenerateArgs& a) {
  auto* generate = yard_cmd.add_subcommand("generate", "write a generated yard file (a valid yard for every seed)");
  generate->add_option("--seed", a.options.seed, "seed of every choice left open")->capture_default_str();
  generate->add_flag("--two-way", a.two_way, "two-way roads everywhere (default: a one-way clockwise ring)");
  generate->add_option("--lanes", a.options.lanes, "cross lanes between the ring's long sides, 0-4 (default: drawn)");
  generate->add_option("--depth", a.options.depth, "rows of bays per station block, 1-4")->capture_default_str();
  generate->add_option("--stations", a.stations, "KIND=N stations of a kind (charging=2), repeatable");
  generate->add_option("--capacity", a.capacity, "KIND=N bays per station of a kind (parking=12), repeatable");
  generate->add_option("--name", a.name, "the yard's name (default: generated-SEED)");
  generate->add_option("--out", a.out, "write the file here instead of stdout");
}

/// Reads KIND=N options into per-kind numbers.
void per_kind(const std::vector<std::string>& items, const char* option,
              std::array<int, yard::core::kStationKindCount>& into) {
  for (const auto& item : items) {
    const auto eq = item.find('=');
    std::optional<yard::core::StationKind> kind;
    if (eq != std::string::npos) kind = yard::core::station_kind_from_string(item.substr(0, eq));
    if (!kind) throw CLI::ValidationError(option, "expected KIND=N with a station kind, got [" + item + "]");
    try {
      into[static_cast<std::size_t>(*kind)] = std::stoi(item.substr(eq + 1));
    } catch (const std::exception&) {
      throw CLI::ValidationError(option, "expected KIND=N with a number, got [" + item + "]");
    }
  }
}

int generate_command(GenerateArgs& a) {
  a.options.one_way = !a.two_way;
  per_kind(a.stations, "--stations", a.options.stations);
  per_kind(a.capacity, "--capacity", a.options.capacity);
  const std::string name = a.name.empty() ? "generated-" + std::to_string(a.options.seed) : a.name;
  const std::string text = yard::config::generate_yard_text(a.options, name);
  if (a.out.empty()) {
    std::cout << text;
    return 0;
  }
  std::ofstream out(a.out, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text)) throw std::runtime_error("cannot write " + a.out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yardsim: the world of a marshaling yard, its in-process runs and the paper's experiment"};
  app.require_subcommand(1);
  RunArgs run;
  add_run_command(app, run);
  ExperimentArgs experiment;
  add_experiment_command(app, experiment);
  yard::cli::PlanArgs plan;
  yard::cli::add_plan_command(app, plan);
  yard::cli::SizeArgs size;
  size.interrupted = &g_interrupted;
  yard::cli::add_size_command(app, size);
  auto* yard_cmd = app.add_subcommand("yard", "inspect yard files");
  yard_cmd->require_subcommand(1);
  auto* show = yard_cmd->add_subcommand("show", "print the map and the capacities of a yard");
  std::string show_path;
  show->add_option("FILE", show_path, "yard file or preset name")->required();
  GenerateArgs generate;
  add_generate_command(*yard_cmd, generate);

  CLI11_PARSE(app, argc, argv);
  try {
    if (*show) {
      print_yard(yard::config::load_yard_file(yard::config::resolve_yard_path(show_path)));
      return 0;
    }
    if (yard_cmd->got_subcommand("generate")) return generate_command(generate);
    if (*run.command) return run_command(run);
    if (app.got_subcommand("experiment")) return experiment_command(experiment);
    if (*plan.command) return yard::cli::plan_command(plan);
    if (*size.command) return yard::cli::size_command(size);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "yardsim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
