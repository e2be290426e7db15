// yard-agent: vehicle agents as a process. Serves one vehicle (--vehicle ID), a range
// (--host-range A-B) or a share of the run's ids (--host I/K), all over one DDS participant.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <thread>

#include "yard/agent/vehicle_host.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/core/hash.hpp"
#include "yard/process/participant.hpp"

namespace {

std::pair<std::uint32_t, std::uint32_t> parse_pair(const std::string& text, char separator, const char* option) {
  const auto at = text.find(separator);
  try {
    if (at == std::string::npos) throw std::invalid_argument(text);
    return {static_cast<std::uint32_t>(std::stoul(text.substr(0, at))),
            static_cast<std::uint32_t>(std::stoul(text.substr(at + 1)))};
  } catch (const std::exception&) {
    throw CLI::ValidationError(
        option, "expected two numbers separated by '" + std::string(1, separator) + "', got [" + text + "]");
  }
}

/// Chaos for paced runs (--slow-share): whether this host is late after deciding tick k, a
/// draw that depends only on the fault seed, the host's label and k.
bool late_after(std::uint64_t seed, const std::string& label, yard::core::Tick k, double share) {
  if (share <= 0.0) return false;
  yard::core::Fnv1a h;
  h.value(seed);
  h.text(label);
  h.value(k);
  return static_cast<double>(h.digest() % 1'000'000U) < share * 1'000'000.0;
}

/// Everything yard-agent's command line says.
struct AgentArgs {
  std::string yard;
  std::optional<std::uint32_t> vehicle;
  std::string range;
  std::string share;
  std::string policy;
  std::optional<std::uint64_t> seed;
  yard::process::ParticipantOptions participant;
  double slow_share = 0.0;
  int slow_ms = 0;
};

void add_options(CLI::App& app, AgentArgs& a) {
  app.add_option("--yard", a.yard, "yard file or preset name; must be the run's yard")->required();
  auto* one = app.add_option("--vehicle", a.vehicle, "serve this one vehicle id");
  auto* many = app.add_option("--host-range", a.range, "serve vehicle ids A-B (inclusive)");
  auto* part = app.add_option("--host", a.share, "serve share I of K of the run's ids (I/K, 0-based)");
  one->excludes(many)->excludes(part);
  many->excludes(part);
  app.add_option("--policy", a.policy, "refuse to run unless the run uses this policy");
  app.add_option("--seed", a.seed, "refuse to run unless the run uses this seed");
  yard::process::add_participant_options(app, a.participant);
  app.add_option("--slow-share", a.slow_share,
                 "chaos for paced runs: after this share of the ticks it decides, the host stalls for --slow-ms, "
                 "as a vehicle computer that falls behind (drawn from --fault-seed)")
      ->check(CLI::Range(0.0, 1.0))
      ->group("Fault injection");
  app.add_option("--slow-ms", a.slow_ms, "how long each stall of --slow-share lasts, milliseconds")
      ->check(CLI::Range(0, 60'000))
      ->group("Fault injection");
}

/// The vehicle ids this process serves in `run`, as its options say.
std::pair<std::uint32_t, std::uint32_t> served_ids(const AgentArgs& a, const yard::core::RunConfig& run) {
  std::uint32_t first = 0;
  std::uint32_t last = 0;
  if (a.vehicle) {
    first = last = *a.vehicle;
  } else if (!a.range.empty()) {
    std::tie(first, last) = parse_pair(a.range, '-', "--host-range");
  } else {
    const auto [index, count] = parse_pair(a.share, '/', "--host");
    if (count == 0 || index >= count) throw CLI::ValidationError("--host", "I/K needs 0 <= I < K");
    const std::uint32_t chunk = (run.vehicle_capacity + count - 1) / count;
    first = index * chunk;
    if (chunk == 0 || first >= run.vehicle_capacity) {
      // A share past the last id serves none but still takes part in the lockstep.
      first = last = run.vehicle_capacity + index;
    } else {
      last = std::min(run.vehicle_capacity, (index + 1) * chunk) - 1;
    }
  }
  if (first > last) throw CLI::ValidationError("--host-range", "A must not be above B");
  return {first, last};
}

/// The identity a secured host uses unless --identity names one: host-I for --host I/K (as
/// deploy/security/make-pki.sh makes them), vehicle-V for --vehicle V, vehicles-A-B for a range.
std::string default_identity(const AgentArgs& a) {
  if (a.vehicle) return "vehicle-" + std::to_string(*a.vehicle);
  if (!a.range.empty()) return "vehicles-" + a.range;
  return "host-" + a.share.substr(0, a.share.find('/'));
}

/// Joins the run, serves its vehicles until the final tick and logs what happened.
int serve(AgentArgs& a, spdlog::logger& log) {
  if (!a.vehicle && a.range.empty() && a.share.empty()) {
    throw CLI::ValidationError("--vehicle/--host-range/--host", "say which vehicles this process serves");
  }
  std::optional<yard::core::PolicyKind> policy;
  if (!a.policy.empty()) {
    policy = yard::core::policy_from_string(a.policy);
    if (!policy) throw CLI::ValidationError("--policy", "unknown policy [" + a.policy + "]");
  }
  const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(a.yard));
  auto& participant = a.participant;
  participant.label = a.vehicle          ? "vehicle " + std::to_string(*a.vehicle)
                      : !a.range.empty() ? "vehicles " + a.range
                                         : "host " + a.share;
  participant.role = yard::transport::Role::vehicles;
  if (participant.identity.empty()) participant.identity = default_identity(a);
  participant.warn = [&log](const std::string& text) { log.warn("{}", text); };
  auto bus = yard::process::open_participant(participant);
  log.info("{}", bus->describe());
  const auto joined = yard::process::join_run(*bus, participant, yard, policy, a.seed);
  const auto& run = joined.sample;
  yard::agent::VehicleHostConfig config;
  config.policy.policy = run.policy;
  config.policy.model = run.model;
  config.policy.window_ticks = run.window_ticks;
  config.policy.orchestrated = yard::process::policy_parameters(participant);
  std::tie(config.first, config.last) = served_ids(a, run);
  log.info("run {} on yard {}, policy {}, model {}: serving vehicles {}-{}", run.run_id, run.yard_name,
           yard::core::to_string(run.policy), yard::core::to_string(run.model), config.first, config.last);
  yard::agent::VehicleHost host(yard, *bus, config);
  host.join(joined);
  host.on_rejection([&log](const std::string& line) { log.warn("{}", line); });
  host.on_rejoin([&log](const std::string& line) { log.warn("{}", line); });
  std::uint64_t stalls = 0;
  auto step = [&](yard::core::Tick k) {
    if (!host.step(k)) return false;
    if (late_after(participant.faults.seed, participant.label, k, a.slow_share)) {
      ++stalls;
      std::this_thread::sleep_for(std::chrono::milliseconds(a.slow_ms));
    }
    return true;
  };
  auto drive = yard::process::drive_options(
      participant, log, [&](yard::core::Tick k) { return host.waiting_for(k); }, [&] { host.resend(); });
  drive.awaits_world = [&](yard::core::Tick k) { return host.awaits_world(k); };
  yard::transport::drive_ticks(
      *bus, step, [&] { return host.finished(); }, drive);
  log.info("run over: {} plan evaluations, {} re-plans, {} resends after a stall; dropped samples: {}",
           host.plan_evaluations(), host.replans(), host.resends(), host.rejections().describe());
  if (host.first_tick().value_or(0) > 0) {
    log.info("joined the run under way at tick {} and took over {} vehicle(s) already in the yard", *host.first_tick(),
             host.recovered());
  }
  if (a.slow_share > 0.0) log.info("stalled {} time(s) for {} ms (--slow-share)", stalls, a.slow_ms);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yard-agent: vehicle agents of a marshaling yard, as one process on the DDS bus"};
  AgentArgs args;
  add_options(app, args);
  CLI11_PARSE(app, argc, argv);
  try {
    yard::process::finish_fault_options(args.participant.faults);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  }
  auto log = spdlog::stderr_color_mt("agent");
  try {
    return serve(args, *log);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const yard::process::RunMismatch& e) {
    log->error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
