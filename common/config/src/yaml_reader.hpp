#pragma once
// What every YAML configuration file of yard::config shares: errors that name the file, the
// line and the key, unknown keys refused with the known ones listed, typed scalars.

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "yard/config/yard_file.hpp"

namespace yard::config {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) const {
    throw ConfigError(source_ + ":" + std::to_string(line) + ": " + key + ": " + message);
  }

  static int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

  void check_keys(const YAML::Node& map, const std::set<std::string>& known, const std::string& prefix) const {
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) fail(line_of(entry.first), prefix + "(key)", "a key must be a plain name");
      const auto key = entry.first.Scalar();
      if (known.count(key) == 0U) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(line_of(entry.first), prefix + key, "unknown key (known: " + list + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const std::string& prefix, int line) const {
    const YAML::Node node = map[key];
    if (!node) fail(line, prefix + key, "missing");
    return node;
  }

  template <typename T>
  T scalar(const YAML::Node& node, const std::string& key, const char* what) const {
    if (!node.IsScalar()) fail(line_of(node), key, std::string("expected ") + what);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(line_of(node), key, std::string("expected ") + what + ", got [" + node.Scalar() + "]");
    }
  }

 protected:
  std::string source_;
};

/// The text of `path`; ConfigError "PATH:0: (file): cannot open the WHAT" if unreadable.
inline std::string read_config_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ":0: (file): cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `parse`: whatever yaml-cpp throws that the reader did not foresee (found by
/// tests/fuzz) still leaves as a ConfigError naming `source` and the line.
template <typename Parse>
auto parse_yaml(const std::string& source, Parse parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": (yaml): " + e.msg);
  }
}

}  // namespace yard::config
