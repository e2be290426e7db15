#pragma once
// The sizing subcommands of yardsim: `plan` (the capacity planner's forecast) and `size`
// (the fewest bays to add for a target, confirmed by simulation). docs/sizing.md.

#include <CLI/CLI.hpp>

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/core/units.hpp"

namespace yard::cli {

/// The policy named on the command line; CLI::ValidationError listing the known ones.
core::PolicyKind parse_policy(const std::string& name);
/// The model named by `name` (--model); throws CLI::ValidationError for an unknown name or
/// a policy the model does not define.
core::Model parse_model(const std::string& name, const std::vector<core::PolicyKind>& policies);

// `yardsim plan`: the capacity planner's forecast of one scenario.
struct PlanArgs {
  std::string yard;
  int demand = 0;
  std::string policy = "adaptive";
  double window_minutes = core::seconds_from_ticks(core::kWindowTicks) / 60.0;
  bool json = false;
  CLI::App* command = nullptr;
};

void add_plan_command(CLI::App& app, PlanArgs& a);
int plan_command(const PlanArgs& a);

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
  const std::atomic<bool>* interrupted = nullptr;  ///< set from a signal handler to stop early
  CLI::App* command = nullptr;
};

void add_size_command(CLI::App& app, SizeArgs& a);
/// 0 when the recommended yard meets the target, 3 when nothing within the limits does.
int size_command(const SizeArgs& a);

}  // namespace yard::cli
