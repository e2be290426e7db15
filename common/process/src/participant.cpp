#include "yard/process/participant.hpp"

#include "yard/config/policy_file.hpp"

#include "yard/transport/builtin.hpp"
#include "yard/transport/registry.hpp"
#include "yard/transport/security.hpp"

namespace yard::process {

void add_participant_options(CLI::App& app, ParticipantOptions& options) {
  add_dds_options(app, options);
  app.add_option("--policy-file", options.policy_file,
                 "policy parameters (YAML, docs/policy-file.md); must be the run's")
      ->envname("YARD_POLICY_FILE");
  add_fault_options(app, options.faults);
}

void add_dds_options(CLI::App& app, ParticipantOptions& options) {
  app.add_option("--transport", options.transport, "cyclonedds or fastdds")
      ->envname("YARD_TRANSPORT")
      ->capture_default_str();
  app.add_option("--domain", options.domain, "DDS domain id")->envname("YARD_DDS_DOMAIN")->check(CLI::Range(0, 232));
  app.add_option("--profile", options.profile, "DDS XML profile (deploy/dds/)")->envname("YARD_DDS_PROFILE");
  app.add_option("--security", options.security,
                 "DDS Security: the yard's PKI folder (deploy/security/make-pki.sh); same vendor everywhere")
      ->envname("YARD_DDS_SECURITY");
  app.add_option("--identity", options.identity, "the identity in the --security folder")
      ->envname("YARD_DDS_IDENTITY")
      ->capture_default_str();
  auto seconds_of = [](std::chrono::milliseconds& into) {
    return [&into](int seconds) { into = std::chrono::seconds(seconds); };
  };
  app.add_option_function<int>("--join-timeout", seconds_of(options.join_timeout),
                               "seconds to wait for yardsim's RunConfig (default 60)")
      ->check(CLI::PositiveNumber);
  app.add_option_function<int>("--idle-timeout", seconds_of(options.idle_timeout),
                               "seconds a tick may take before giving up (default 60)")
      ->check(CLI::PositiveNumber);
}

void add_fault_options(CLI::App& app, transport::FaultPlan& faults) {
  const std::string group = "Fault injection (what this participant receives)";
  app.add_option("--drop", faults.drop, "share of received samples dropped, every topic (0-1)")->group(group);
  app.add_option_function<std::vector<std::string>>(
         "--drop-topic",
         [&faults](const std::vector<std::string>& items) {
           for (const auto& item : items) {
             const auto at = item.find('=');
             if (at == std::string::npos) {
               throw CLI::ValidationError("--drop-topic", "expected TOPIC=SHARE, got [" + item + "]");
             }
             try {
               faults.drop_by_topic[item.substr(0, at)] = std::stod(item.substr(at + 1));
             } catch (const std::exception&) {
               throw CLI::ValidationError("--drop-topic", "expected a number after '=' in [" + item + "]");
             }
           }
         },
         "TOPIC=SHARE: drop this share of one topic (VehicleState=0.3), repeatable")
      ->group(group);
  app.add_option("--duplicate", faults.duplicate, "share of received samples delivered twice (0-1)")->group(group);
  app.add_option("--reorder", faults.reorder, "share held back behind later samples (0-1)")->group(group);
  app.add_option("--delay", faults.delay_ticks,
                 "delay a share of samples (--delay-share, default 0.1) by this many ticks")
      ->group(group);
  app.add_option("--delay-share", faults.delay_share, "share of samples --delay applies to (0-1)")->group(group);
  app.add_option("--stall-states-at", faults.stall_states_at,
                 "from this tick on, no VehicleState arrives until the participant opens its readers again")
      ->group(group)
      ->check(CLI::NonNegativeNumber);
  app.add_option(
         "--cut-stations-at", faults.cut_stations_at,
         "from this tick on, nothing from the stations host arrives until the participant joins the domain again")
      ->group(group)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--fault-seed", faults.seed, "seed of the fault draws")->group(group)->capture_default_str();
}

void finish_fault_options(transport::FaultPlan& faults) {
  if (faults.delay_ticks > 0 && faults.delay_share == 0.0) faults.delay_share = 0.1;
  try {
    transport::validate(faults);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("fault injection", e.what());
  }
}

core::OrchestratedConfig policy_parameters(const ParticipantOptions& options) {
  if (options.policy_file.empty()) return {};
  return config::load_policy_file(options.policy_file);
}

std::unique_ptr<transport::Bus> open_participant(const ParticipantOptions& options) {
  transport::register_builtin_transports();
  if (!transport::transport_features(options.transport).crosses_processes) {
    throw std::runtime_error("transport [" + options.transport + "] cannot reach other processes");
  }
  transport::BusOptions bus;
  bus.domain_id = options.domain;
  bus.profile = options.profile;
  bus.faults = options.faults;
  bus.label = options.label;
  bus.role = options.role;
  if (!options.security.empty()) bus.security = transport::security_files(options.security, options.identity);
  return transport::make_bus(options.transport, bus);
}

transport::Received<core::RunConfig> join_run(transport::Bus& bus, const ParticipantOptions& options,
                                              const core::Yard& yard, std::optional<core::PolicyKind> policy,
                                              std::optional<std::uint64_t> seed) {
  const auto parameters = policy_parameters(options);
  transport::Received<core::RunConfig> run;
  try {
    run = transport::await_run_config(bus, options.join_timeout, options.warn);
  } catch (const std::runtime_error& e) {
    if (options.security.empty()) throw;
    throw std::runtime_error(std::string(e.what()) + " (" + transport::kSecuredPeersHint + ")");
  }
  auto diff = transport::run_mismatch(run.sample, yard, policy, seed);
  if (const auto hash = core::parameters_hash(parameters); run.sample.policy_hash != hash) {
    diff += (diff.empty() ? "" : "; ") + std::string("policy parameters: the run's digest ") +
            std::to_string(run.sample.policy_hash) + ", this process's " + std::to_string(hash) + " (" +
            config::describe(parameters) + ", from " +
            (options.policy_file.empty() ? std::string("no --policy-file") : options.policy_file) + ")";
  }
  if (!diff.empty()) throw RunMismatch("refusing to run: " + diff);
  return run;
}

transport::DriveOptions drive_options(const ParticipantOptions& options, spdlog::logger& log,
                                      std::function<std::string(core::Tick)> explain, std::function<void()> resend) {
  transport::DriveOptions drive;
  drive.idle = options.idle_timeout;
  drive.explain = std::move(explain);
  drive.resend = std::move(resend);
  drive.warn = [&log](const std::string& text) { log.warn("{}", text); };
  return drive;
}

}  // namespace yard::process
