#pragma once
/// Loading policy files (YAML; format in docs/policy-file.md): the parameters every planner
/// of a run uses. Keys left out keep the paper's values.

#include <string>

#include "yard/core/orchestrated.hpp"

namespace yard::config {

/// Parses and validates the policy parameters in `path`. Throws ConfigError naming file,
/// key and line for every problem: unreadable file, YAML syntax, unknown keys, wrong types,
/// values out of range.
core::OrchestratedConfig load_policy_file(const std::string& path);

/// Same, from text; `source_name` stands for the file name in messages.
core::OrchestratedConfig load_policy_text(const std::string& text, const std::string& source_name);

/// Throws ConfigError, naming `source` (the file), when `parameters` turn on an admission
/// limit and `policy` is not adaptive: no other policy has a gate to apply it to.
void check_parameters_apply(core::PolicyKind policy, const core::OrchestratedConfig& parameters,
                            const std::string& source);

/// The parameters in words, for logs and refusals ("priority 60/20/5/1, horizon 250, wait
/// slack 64").
std::string describe(const core::OrchestratedConfig& parameters);

}  // namespace yard::config
