// yardsim: the world of the marshaling yard, the in-process run and the experiment runner.
#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "yard/config/yard_file.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yardsim: the world of a marshaling yard, its in-process runs and the paper's experiment"};
  app.require_subcommand(1);

  auto* run = app.add_subcommand("run", "run one five-hour scenario (with drain) and print its summary");
  std::string yard_arg;
  std::uint32_t demand = 60;
  std::string policy_name = "orchestrated";
  std::uint64_t seed = 1;
  std::string trace_path;
  bool json = false;
  bool no_drain = false;
  std::string transport = "inproc";
  run->add_option("--yard", yard_arg, "yard file or preset name (small, medium, large)")->required();
  run->add_option("--demand", demand, "expected arrivals in the arrival window")->check(CLI::Range(1U, 100000U));
  double window_minutes = yard::core::seconds_from_ticks(yard::core::kWindowTicks) / 60.0;
  run->add_option("--window", window_minutes,
                  "minutes of the arrival window (the paper's peak period is 300); arrivals come at the rate "
                  "demand / window")
      ->check(CLI::Range(1.0, 6000.0));
  run->add_option("--policy", policy_name, "isolated, orchestrated, orchestrated-metered or adaptive");
  run->add_option("--seed", seed, "seed of every random draw of the run");
  run->add_option("--trace", trace_path, "write the JSON-lines trace to this file");
  run->add_flag("--json", json, "print the summary as one JSON object");
  run->add_flag("--no-drain", no_drain, "stop at the end of the window instead of draining the yard");
  int domain = 0;
  std::string profile;
  run->add_option("--transport", transport,
                  "bus backend: inproc, or cyclonedds / fastdds (all participants in this process, over DDS)")
      ->envname("YARD_TRANSPORT");
  run->add_option("--domain", domain, "DDS domain id")->envname("YARD_DDS_DOMAIN")->check(CLI::Range(0, 232));
  run->add_option("--profile", profile, "DDS XML profile (deploy/dds/)")->envname("YARD_DDS_PROFILE");
  int external = 0;
  int start_timeout_s = 60;
  int tick_timeout_s = 30;
  double pace = 0.0;
  run->add_option("--external", external,
                  "stations and vehicle agents are this many other processes (yard-station, yard-agent); "
                  "0 runs them in this process")
      ->check(CLI::Range(0, 1000));
  run->add_option("--start-timeout", start_timeout_s, "seconds for every participant to join")
      ->check(CLI::PositiveNumber);
  run->add_option("--pace", pace, "pace ticks at this many times real time (1 = 2.236 s a tick); 0 = unpaced")
      ->check(CLI::Range(0.0, 1e6));
  run->add_option("--tick-timeout", tick_timeout_s, "seconds a tick may take before the run fails")
      ->check(CLI::PositiveNumber);
  double stop_after_s = 5.0;
  run->add_option("--stop-after", stop_after_s,
                  "paced runs: seconds a vehicle's state may be late before it is declared stopped (its agent "
                  "gone) and held as an obstacle until its host comes back, instead of failing the run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  yard::transport::FaultPlan faults;
  yard::process::add_fault_options(*run, faults);

  auto* experiment = app.add_subcommand("experiment", "run the paper's grid and write CSV files and plots");
  std::string out_dir;
  std::uint32_t seeds = 30;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::vector<std::string> yard_names;
  std::vector<std::string> policy_names;
  std::vector<std::uint32_t> demands;
  bool no_plots = false;
  bool quiet = false;
  experiment->add_option("--out", out_dir, "output directory")->required();
  experiment->add_option("--seeds", seeds, "seeds 1..N per configuration")->check(CLI::Range(1U, 100000U));
  experiment->add_option("--jobs", jobs, "worker threads")->check(CLI::Range(1U, 256U));
  experiment->add_option("--yards", yard_names, "presets or yard files (default: small medium large)");
  experiment->add_option("--policies", policy_names,
                         "policies (default: isolated orchestrated orchestrated-metered adaptive)");
  experiment->add_option("--demands", demands, "demand levels for yards that are not presets, or to override");
  experiment->add_flag("--no-plots", no_plots, "write the CSV files only");
  experiment->add_flag("--quiet", quiet, "no progress on stderr");

  auto* yard_cmd = app.add_subcommand("yard", "inspect yard files");
  yard_cmd->require_subcommand(1);
  auto* show = yard_cmd->add_subcommand("show", "print the map and the capacities of a yard");
  std::string show_path;
  show->add_option("FILE", show_path, "yard file or preset name")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*show) {
      print_yard(yard::config::load_yard_file(yard::config::resolve_yard_path(show_path)));
      return 0;
    }
    if (*run) {
      yard::process::finish_fault_options(faults);
      yard::transport::register_builtin_transports();
      (void)yard::transport::transport_features(transport);  // an unknown name lists the known ones
      const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(yard_arg));
      yard::sim::RunOptions options;
      options.world.demand = demand;
      options.world.policy = parse_policy(policy_name);
      options.world.seed = seed;
      options.world.drain = !no_drain;
      if (run->count("--window") > 0)
        options.world.window_ticks = yard::core::ticks_from_seconds(window_minutes * 60.0);
      options.transport = transport;
      options.bus.domain_id = domain;
      options.bus.profile = profile;
      options.bus.faults = faults;
      options.external_participants = external;
      options.start_timeout = std::chrono::seconds(start_timeout_s);
      options.tick_timeout = std::chrono::seconds(tick_timeout_s);
      if (external > 0 && !yard::transport::transport_features(transport).crosses_processes) {
        throw std::runtime_error("--external needs a transport that reaches other processes, not [" + transport + "]");
      }
      options.pace = pace;
      options.stop_after = std::chrono::milliseconds(static_cast<std::int64_t>(stop_after_s * 1000.0));
      options.on_incident = [](const std::string& line) { std::cerr << "yardsim: " << line << "\n"; };
      if (transport != "inproc") {
        // The same description every process logs: profile, domain and QoS of its participant.
        options.on_transport = [](const std::string& text) { std::cerr << "yardsim: " << text << "\n"; };
      }
      std::ofstream trace;
      const std::string partial = trace_path + ".partial";
      if (!trace_path.empty()) {
        trace.open(partial, std::ios::binary | std::ios::trunc);
        if (!trace) throw std::runtime_error("cannot write trace file " + partial);
        options.trace = &trace;
      }
      yard::sim::RunSummary summary;
      try {
        summary = yard::sim::run_in_process(yard, options);
      } catch (...) {
        if (!trace_path.empty()) std::filesystem::remove(partial);
        throw;
      }
      if (!trace_path.empty()) {
        trace.close();
        std::filesystem::rename(partial, trace_path);
      }
      if (json)
        std::cout << yard::sim::to_json(summary).dump() << "\n";
      else
        yard::sim::print_text(std::cout, summary);
      return 0;
    }
    if (*experiment) {
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      yard::sim::ExperimentOptions options;
      options.out_dir = out_dir;
      options.seeds = seeds;
      options.jobs = jobs;
      options.plots = !no_plots;
      options.quiet = quiet;
      options.interrupted = &g_interrupted;
      if (!policy_names.empty()) {
        options.policies.clear();
        for (const auto& p : policy_names) options.policies.push_back(parse_policy(p));
      }
      const auto grid = yard::sim::paper_grid();
      for (const auto& name : yard_names) {
        yard::sim::ExperimentCell cell{name, name, demands};
        for (const auto& preset : grid) {
          if (preset.yard_name == name && demands.empty()) cell = preset;
        }
        if (cell.demands.empty()) {
          throw CLI::ValidationError("--demands", "yard [" + name + "] is not a preset: give --demands");
        }
        options.yards.push_back(cell);
      }
      if (yard_names.empty() && !demands.empty()) {
        for (auto cell : grid) {
          cell.demands = demands;
          options.yards.push_back(cell);
        }
      }
      if (!yard::sim::run_experiment(options)) {
        std::cerr << "yardsim: interrupted; no result file was written\n";
        return 130;
      }
      if (!quiet) std::cerr << "yardsim: wrote " << out_dir << "/runs.csv, summary.csv and plots\n";
      return 0;
    }
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "yardsim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
