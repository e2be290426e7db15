#include "sizing_commands.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "yard/config/yard_file.hpp"
#include "yard/planner/plan.hpp"
#include "yard/planner/size.hpp"
#include "yard/sim/experiment.hpp"
#include "yard/sim/run.hpp"

namespace yard::cli {
namespace {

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

/// Seeds 1..seeds of `spec` in one process each, `jobs` at a time.
yard::sim::ConfigurationSummary simulate(const yard::core::YardSpec& spec, const SizeArgs& a,
                                         yard::core::PolicyKind policy) {
  const auto y = yard::core::Yard::build(spec);
  std::vector<yard::sim::RunSummary> runs(a.seeds);
  std::atomic<std::uint32_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned j = 0; j < std::max(1U, a.jobs); ++j) {
    workers.emplace_back([&] {
      for (std::uint32_t i = next++; i < a.seeds && !(a.interrupted != nullptr && *a.interrupted); i = next++) {
        yard::sim::RunOptions options;
        options.world.demand = static_cast<std::uint32_t>(a.demand);
        options.world.policy = policy;
        options.world.seed = i + 1;
        runs[i] = yard::sim::run_in_process(y, options);
      }
    });
  }
  for (auto& w : workers) w.join();
  if (a.interrupted != nullptr && *a.interrupted) throw std::runtime_error("interrupted");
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

}  // namespace

core::PolicyKind parse_policy(const std::string& name) {
  if (auto policy = core::policy_from_string(name)) return *policy;
  throw CLI::ValidationError(
      "--policy", "unknown policy [" + name + "] (known: isolated, orchestrated, orchestrated-metered, adaptive)");
}

core::Model parse_model(const std::string& name, const std::vector<core::PolicyKind>& policies) {
  const auto model = core::model_from_string(name);
  if (!model) throw CLI::ValidationError("--model", "unknown model [" + name + "] (known: yardmesh, paper)");
  for (const auto policy : policies) {
    if (!core::model_defines(*model, policy)) {
      throw CLI::ValidationError("--model", std::string("model [") + name + "] defines only the paper's policies " +
                                                "isolated and orchestrated, not [" + core::to_string(policy) + "]");
    }
  }
  return *model;
}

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

}  // namespace yard::cli
