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

#include "yard/config/policy_file.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/config/yard_generator.hpp"
#include "yard/planner/plan.hpp"
#include "yard/planner/size.hpp"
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

yard::core::PolicyKind parse_policy(const std::string& name) {
  if (auto policy = yard::core::policy_from_string(name)) return *policy;
  throw CLI::ValidationError(
      "--policy", "unknown policy [" + name + "] (known: isolated, orchestrated, orchestrated-metered, adaptive)");
}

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
  run->add_option("--start-timeout", a.start_timeout_s, "seconds for every participant to join")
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
                         "policies (default: isolated orchestrated orchestrated-metered adaptive)");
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
  }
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

/// `yardsim plan`: the capacity planner's forecast of one scenario.
struct PlanArgs {
  std::string yard;
  int demand = 0;
  std::string policy = "adaptive";
  double window_minutes = yard::core::seconds_from_ticks(yard::core::kWindowTicks) / 60.0;
  bool json = false;
  CLI::App* command = nullptr;
};

void add_plan_command(CLI::App& app, PlanArgs& a) {
  a.command =
      app.add_subcommand("plan", "predict a scenario's throughput, bottleneck and failure risk without simulating");
  a.command->add_option("--yard", a.yard, "preset name (small, medium, large) or yard file")->required();
  a.command->add_option("--demand", a.demand, "vehicles arriving in the window")
      ->required()
      ->check(CLI::Range(0, 1'000'000));
  a.command->add_option("--policy", a.policy, "isolated, orchestrated, orchestrated-metered or adaptive")
      ->capture_default_str();
  a.command->add_option("--window", a.window_minutes, "arrival window in minutes")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100'000.0));
  a.command->add_flag("--json", a.json, "print the forecast as JSON (keys as in the run summary)");
}

nlohmann::json forecast_json(const yard::planner::PlanForecast& f, const PlanArgs& a, const yard::core::Yard& y) {
  nlohmann::json kinds = nlohmann::json::object();
  for (int k = 0; k < yard::core::kStationKindCount; ++k) {
    const auto& kf = f.kinds[static_cast<std::size_t>(k)];
    kinds[yard::core::to_string(static_cast<yard::core::StationKind>(k))] = {{"capacity", kf.capacity},
                                                                             {"bound_per_hour", kf.bound_per_hour},
                                                                             {"utilization", kf.utilization},
                                                                             {"peak_waiting", kf.peak_waiting}};
  }
  return {{"yard", y.name()},
          {"demand", a.demand},
          {"policy", a.policy},
          {"window_minutes", a.window_minutes},
          {"throughput_window", f.throughput_window},
          {"throughput_drain", f.throughput_drain},
          {"exited_in_window", f.exited_in_window},
          {"exited", f.exited},
          {"last_exit_hours", f.last_exit_hours},
          {"bottleneck", yard::core::to_string(f.bottleneck)},
          {"bound_per_hour", f.bound_per_hour},
          {"load", f.load},
          {"peak_outside", f.peak_outside},
          {"peak_in_yard", f.peak_in_yard},
          {"failure_risk", f.failure_risk},
          {"failure_basis", f.failure_basis},
          {"utilization", kinds}};
}

void print_forecast(const yard::planner::PlanForecast& f, const PlanArgs& a, const yard::core::Yard& y) {
  std::cout << std::fixed << std::setprecision(2);
  std::cout << "yard " << y.name() << ", demand " << a.demand << " in " << a.window_minutes << " min, policy "
            << a.policy << " (forecast of the fluid model, docs/sizing.md)\n";
  std::cout << "  bottleneck: " << yard::core::to_string(f.bottleneck) << ", bound " << f.bound_per_hour
            << " veh/h, load " << f.load << (f.load > 1.0 ? " (overloaded)" : "") << "\n";
  std::cout << "  throughput: window " << f.throughput_window << " veh/h, drain " << f.throughput_drain
            << " veh/h; last exit after " << f.last_exit_hours << " h\n";
  std::cout << "  peak: " << f.peak_in_yard << " vehicles inside, " << f.peak_outside << " waiting outside\n";
  std::cout << "  failure risk: " << f.failure_risk << " (" << f.failure_basis << ")\n";
  std::cout << "  kind        bays  bound/h  utilization  peak waiting\n";
  for (int k = 0; k < yard::core::kStationKindCount; ++k) {
    const auto& kf = f.kinds[static_cast<std::size_t>(k)];
    std::cout << "  " << std::left << std::setw(11) << yard::core::to_string(static_cast<yard::core::StationKind>(k))
              << std::right << std::setw(5) << kf.capacity << std::setw(9) << kf.bound_per_hour << std::setw(13)
              << kf.utilization << std::setw(14) << kf.peak_waiting << "\n";
  }
}

int plan_command(const PlanArgs& a) {
  const auto y = yard::config::load_yard_file(yard::config::resolve_yard_path(a.yard));
  yard::planner::PlanRequest request;
  request.demand = a.demand;
  request.policy = parse_policy(a.policy);
  request.window_minutes = a.window_minutes;
  const auto forecast = yard::planner::plan(y, request);
  if (a.json) {
    std::cout << forecast_json(forecast, a, y).dump(2) << "\n";
  } else {
    print_forecast(forecast, a, y);
  }
  return 0;
}

/// `yardsim size`: the fewest bays to add to a yard for a target, found with the planner and
/// confirmed by simulation.
struct SizeArgs {
  std::string yard;
  int demand = 0;
  std::string policy = "adaptive";
  std::optional<double> throughput;
  std::optional<double> drain;
  double max_failure_rate = 0.05;
  int max_added = 60;
  std::uint32_t seeds = 10;
  unsigned jobs = 2;
  int rounds = 4;
  std::string out;
  CLI::App* command = nullptr;
};

void add_size_command(CLI::App& app, SizeArgs& a) {
  a.command = app.add_subcommand("size", "recommend the fewest added bays that meet a throughput and failure target");
  a.command->add_option("--yard", a.yard, "the base yard: preset name or yard file")->required();
  a.command->add_option("--demand", a.demand, "vehicles arriving in the window")
      ->required()
      ->check(CLI::Range(1, 1'000'000));
  a.command->add_option("--policy", a.policy, "the policy the yard runs")->capture_default_str();
  a.command->add_option("--throughput", a.throughput, "window throughput to reach, vehicles/h");
  a.command->add_option("--drain", a.drain, "drain throughput to reach, vehicles/h");
  a.command->add_option("--max-failure-rate", a.max_failure_rate, "share of runs that may fail")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  a.command->add_option("--max-added", a.max_added, "most bays to add")
      ->capture_default_str()
      ->check(CLI::Range(0, 10'000));
  a.command->add_option("--seeds", a.seeds, "simulated runs that confirm the answer (0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0U, 10'000U));
  a.command->add_option("--jobs", a.jobs, "worker threads for the confirming runs")->check(CLI::Range(1U, 256U));
  a.command->add_option("--rounds", a.rounds, "searches again with a raised target when simulation falls short")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  a.command->add_option("--out", a.out, "write the recommended yard file here (default: stdout)");
}

/// Seeds 1..seeds of `spec` in one process each, `jobs` at a time.
yard::sim::ConfigurationSummary simulate(const yard::core::YardSpec& spec, const SizeArgs& a,
                                         yard::core::PolicyKind policy) {
  const auto y = yard::core::Yard::build(spec);
  std::vector<yard::sim::RunSummary> runs(a.seeds);
  std::atomic<std::uint32_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned j = 0; j < std::max(1U, a.jobs); ++j) {
    workers.emplace_back([&] {
      for (std::uint32_t i = next++; i < a.seeds && !g_interrupted; i = next++) {
        yard::sim::RunOptions options;
        options.world.demand = static_cast<std::uint32_t>(a.demand);
        options.world.policy = policy;
        options.world.seed = i + 1;
        runs[i] = yard::sim::run_in_process(y, options);
      }
    });
  }
  for (auto& w : workers) w.join();
  if (g_interrupted) throw std::runtime_error("interrupted");
  return yard::sim::summarize(runs).at(0);
}

/// The simulated miss of the target, as factors to raise the planner's targets by (1: met).
bool confirmed(const yard::sim::ConfigurationSummary& sim, const SizeArgs& a, yard::planner::SizeTarget& raised) {
  bool met = static_cast<double>(sim.failures) <= a.max_failure_rate * sim.runs;
  if (a.throughput && sim.throughput_window_mean < *a.throughput) {
    met = false;
    raised.throughput_window = *raised.throughput_window * *a.throughput / std::max(sim.throughput_window_mean, 1e-9);
  }
  if (a.drain && sim.throughput_drain_mean < *a.drain) {
    met = false;
    raised.throughput_drain = *raised.throughput_drain * *a.drain / std::max(sim.throughput_drain_mean, 1e-9);
  }
  if (static_cast<double>(sim.failures) > a.max_failure_rate * sim.runs) raised.max_failure_rate /= 2.0;
  return met;
}

void print_added(const yard::planner::SizeResult& r) {
  std::cerr << "  added:";
  int total = 0;
  for (int k = 0; k < yard::core::kStationKindCount; ++k) {
    if (r.added[static_cast<std::size_t>(k)] == 0) continue;
    std::cerr << " " << r.added[static_cast<std::size_t>(k)] << " "
              << yard::core::to_string(static_cast<yard::core::StationKind>(k));
    total += r.added[static_cast<std::size_t>(k)];
  }
  std::cerr << (total == 0 ? " nothing" : "") << " (" << total << " bays)\n";
  std::cerr << "  planner: window " << r.forecast.throughput_window << " veh/h, drain " << r.forecast.throughput_drain
            << " veh/h, failure risk " << r.forecast.failure_risk << ", bottleneck "
            << yard::core::to_string(r.forecast.bottleneck) << "\n";
}

/// How far the best yard misses each target, by simulation where it ran, else by the planner.
void print_short(const SizeArgs& a, const yard::planner::PlanForecast& f,
                 const std::optional<yard::sim::ConfigurationSummary>& sim) {
  const char* by = sim ? " (simulated)" : " (planner)";
  if (a.throughput) {
    const double got = sim ? sim->throughput_window_mean : f.throughput_window;
    std::cerr << "\n  window throughput " << got << " of " << *a.throughput << " veh/h" << by;
  }
  if (a.drain) {
    const double got = sim ? sim->throughput_drain_mean : f.throughput_drain;
    std::cerr << "\n  drain throughput " << got << " of " << *a.drain << " veh/h" << by;
  }
  const double rate = sim ? static_cast<double>(sim->failures) / std::max(1U, sim->runs) : f.failure_risk;
  std::cerr << "\n  failure " << (sim ? "rate " : "risk ") << rate << ", at most " << a.max_failure_rate << " asked"
            << by << "\n";
}

int size_command(const SizeArgs& a) {
  if (!a.throughput && !a.drain) throw CLI::ValidationError("size", "give --throughput, --drain or both");
  const auto base_yard = yard::config::load_yard_file(yard::config::resolve_yard_path(a.yard));
  const auto base = yard::config::yard_spec(base_yard);
  yard::planner::PlanRequest request;
  request.demand = a.demand;
  request.policy = parse_policy(a.policy);
  yard::planner::SizeTarget target{a.throughput, a.drain, a.max_failure_rate};
  std::cerr << std::fixed << std::setprecision(2);
  yard::planner::SizeResult result;
  std::optional<yard::sim::ConfigurationSummary> last;
  bool met = false;
  for (int round = 1; round <= a.rounds && !met; ++round) {
    result = yard::planner::size_yard(base, request, target, a.max_added);
    std::cerr << "search " << round << ": " << (result.met ? "the planner meets the target" : "the planner falls short")
              << "\n";
    print_added(result);
    if (!result.met) break;
    if (a.seeds == 0) {
      met = true;
      break;
    }
    const auto sim = simulate(result.spec, a, request.policy);
    last = sim;
    std::cerr << "  simulated (" << sim.runs << " seeds): window " << sim.throughput_window_mean << " ± "
              << sim.throughput_window_ci95 << " veh/h, drain " << sim.throughput_drain_mean << " ± "
              << sim.throughput_drain_ci95 << " veh/h, failures " << sim.failures << "/" << sim.runs << "\n";
    met = confirmed(sim, a, target);
  }
  if (met) {
    std::cerr << "recommended: the yard below meets the target\n";
  } else {
    if (result.stalled) {
      std::cerr << "not met: no more bays of any kind raise the forecast (the demand or the window limits it)";
    } else {
      std::cerr << "not met within the limits (" << a.max_added << " added bays, " << a.rounds << " rounds)";
    }
    std::cerr << "; the yard below is the best found, and it falls short by";
    print_short(a, result.forecast, last);
  }
  const std::string text = yard::config::yard_text(result.spec);
  if (a.out.empty()) {
    std::cout << text;
  } else {
    std::ofstream out(a.out, std::ios::binary | std::ios::trunc);
    if (!out || !(out << text)) throw std::runtime_error("cannot write " + a.out);
  }
  return met ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yardsim: the world of a marshaling yard, its in-process runs and the paper's experiment"};
  app.require_subcommand(1);
  RunArgs run;
  add_run_command(app, run);
  ExperimentArgs experiment;
  add_experiment_command(app, experiment);
  PlanArgs plan;
  add_plan_command(app, plan);
  SizeArgs size;
  add_size_command(app, size);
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
    if (*plan.command) return plan_command(plan);
    if (*size.command) return size_command(size);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "yardsim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
