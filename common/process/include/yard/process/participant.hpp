#pragma once
/// What every agent process (yard-agent, yard-station, an embedded vehicle) does around its
/// host: read the transport options, open its one DDS participant, join the run yardsim
/// publishes, and drive the lockstep ticks with a log line when a tick stalls.

#include <spdlog/logger.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "yard/core/orchestrated.hpp"
#include "yard/core/yard.hpp"
#include "yard/transport/fault_bus.hpp"
#include "yard/transport/lockstep.hpp"
#include "yard/transport/topics.hpp"

namespace yard::process {

struct ParticipantOptions {
  std::string transport = "cyclonedds";
  int domain = 0;
  std::string profile;  ///< DDS XML profile; empty: the vendor's defaults or its own variable
  std::chrono::milliseconds join_timeout{std::chrono::seconds(60)};  ///< wait this long for RunConfig
  std::chrono::milliseconds idle_timeout{std::chrono::seconds(60)};  ///< one tick may take this long
  transport::FaultPlan faults;                       ///< injected into what this participant receives (chaos tests)
  std::string label = "participant";                 ///< names the participant for its fault draws
  std::string policy_file;                           ///< policy parameters (docs/policy-file.md); empty: the paper's
  transport::Role role = transport::Role::vehicles;  ///< what the participant writes (topics.hpp)
  std::string security;  ///< PKI folder (deploy/security/make-pki.sh); empty: a plain participant
  /// The identity in `security` to use; the executable sets its default before parsing.
  std::string identity;
  /// Told what joining did on its own (joining the domain again); none: nobody is told.
  std::function<void(const std::string&)> warn;
};

/// The policy parameters `options` names: its policy file, or the paper's without one.
/// Throws config::ConfigError for a bad file.
core::OrchestratedConfig policy_parameters(const ParticipantOptions& options);

/// Adds the fault-injection options (--drop, --drop-topic, --duplicate, --reorder, --delay,
/// --delay-share, --fault-seed) to `app`; call finish_fault_options after parsing.
void add_fault_options(CLI::App& app, transport::FaultPlan& faults);
/// Fills in defaults (--delay alone delays 10 % of samples) and throws CLI::ValidationError
/// saying what is wrong when the plan is not valid.
void finish_fault_options(transport::FaultPlan& faults);

/// Adds --transport, --domain, --profile, --security, --identity (with YARD_TRANSPORT,
/// YARD_DDS_DOMAIN, YARD_DDS_PROFILE, YARD_DDS_SECURITY and YARD_DDS_IDENTITY), --policy-file
/// (YARD_POLICY_FILE), --join-timeout, --idle-timeout and the fault options to `app`.
/// `options` must outlive parsing.
void add_participant_options(CLI::App& app, ParticipantOptions& options);
/// Only the DDS ones: --transport, --domain, --profile, --security, --identity, --join-timeout
/// and --idle-timeout, for a participant that reads without planning or being tested by chaos.
void add_dds_options(CLI::App& app, ParticipantOptions& options);

/// Opens this process's participant, secured when `options.security` names a PKI folder.
/// Throws std::runtime_error for a transport that is unknown, not built, or cannot reach other
/// processes, and transport::TransportError for missing or unreadable security files.
std::unique_ptr<transport::Bus> open_participant(const ParticipantOptions& options);

/// The run differs from what this process was started for (yard, policy or seed).
class RunMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Waits for yardsim's RunConfig and checks it against `yard` and, when given, the policy
/// and seed this process was started with. Throws RunMismatch saying what differs, or
/// std::runtime_error after the join timeout. The sender is yardsim's: hand the result to the
/// host's join() so that it trusts lockstep samples from yardsim alone.
transport::Received<core::RunConfig> join_run(transport::Bus& bus, const ParticipantOptions& options,
                                              const core::Yard& yard,
                                              std::optional<core::PolicyKind> policy = std::nullopt,
                                              std::optional<std::uint64_t> seed = std::nullopt);

/// Drive options with the idle timeout of `options`, warnings to `log`, `explain` saying
/// what a stalled tick lacks and `resend` sending the host's recent samples again. `log`
/// must outlive the returned options.
transport::DriveOptions drive_options(const ParticipantOptions& options, spdlog::logger& log,
                                      std::function<std::string(core::Tick)> explain, std::function<void()> resend);

}  // namespace yard::process
