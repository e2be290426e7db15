#pragma once
/// Loading yard files (YAML with an ASCII map; format in docs/yard-format.md).

#include <stdexcept>
#include <string>

#include "yard/core/yard.hpp"

namespace yard::config {

/// A configuration error. what() reads "FILE:LINE: KEY: message", one line per problem.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses, validates and builds the yard in `path`. Throws ConfigError naming file, key and
/// line for every problem: unreadable file, YAML syntax, unknown or missing keys, wrong
/// types, and every geometry problem of core::Yard::validate.
core::Yard load_yard_file(const std::string& path);

/// Same, from text; `source_name` stands for the file name in messages.
core::Yard load_yard_text(const std::string& text, const std::string& source_name);

/// What `yard` was built from: name, description, map and stations.
core::YardSpec yard_spec(const core::Yard& yard);

/// A yard file's text (YAML, docs/yard-format.md) for `spec`; loading it gives `spec` back.
std::string yard_text(const core::YardSpec& spec);

/// Resolves a yard argument: an existing file path, or a preset name (small, medium, large)
/// looked up in the preset directories (YARD_PRESET_DIR, the source tree, the install). A
/// directory is never taken for a file, so a folder named like a preset does not hide it.
std::string resolve_yard_path(const std::string& name_or_path);

}  // namespace yard::config
