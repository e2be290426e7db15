#include "yard/config/yard_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "yaml_reader.hpp"

#ifndef YARD_SOURCE_PRESET_DIR
#define YARD_SOURCE_PRESET_DIR ""
#endif
#ifndef YARD_INSTALL_PRESET_DIR
#define YARD_INSTALL_PRESET_DIR ""
#endif

namespace yard::config {
namespace {

class Loader : public YamlReader {
 public:
  explicit Loader(std::string source) : YamlReader(std::move(source)) {}

  core::Cell cell(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 2) fail(line_of(node), key, "expected a cell [x, y]");
    const int x = scalar<int>(node[0], key, "an integer column");
    const int y = scalar<int>(node[1], key, "an integer row");
    if (x < 0 || y < 0 || x > 4000 || y > 4000) fail(line_of(node), key, "cell outside the map");
    return core::Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)};
  }

  core::Yard load(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      fail(e.mark.line + 1, "(syntax)", e.msg);
    }
    if (!root.IsMap()) fail(1, "(document)", "a yard file is a mapping with keys name, map and stations");
    check_keys(root, {"name", "description", "map", "stations"}, "");
    core::YardSpec spec;
    spec.name = scalar<std::string>(require(root, "name", "", 1), "name", "a name");
    lines_["name"] = line_of(root["name"]);
    if (root["description"]) spec.description = scalar<std::string>(root["description"], "description", "text");
    const YAML::Node map = require(root, "map", "", 1);
    if (!map.IsScalar()) fail(line_of(map), "map", "expected a block of text (map: |)");
    lines_["map"] = line_of(map) + 1;
    std::istringstream rows(map.Scalar());
    for (std::string row; std::getline(rows, row);) {
      if (!row.empty() && row.back() == '\r') row.pop_back();
      if (!row.empty()) spec.map.push_back(row);
    }
    const YAML::Node stations = require(root, "stations", "", 1);
    if (!stations.IsSequence()) fail(line_of(stations), "stations", "expected a list of stations");
    lines_["stations"] = line_of(stations);
    for (std::size_t i = 0; i < stations.size(); ++i) {
      const YAML::Node s = stations[i];
      const std::string prefix = "stations[" + std::to_string(i) + "].";
      if (!s.IsMap()) fail(line_of(s), "stations[" + std::to_string(i) + "]", "expected a mapping");
      check_keys(s, {"name", "kind", "symbol", "capacity", "gate", "exit"}, prefix);
      const int line = line_of(s);
      lines_["stations[" + std::to_string(i) + "]"] = line;
      core::StationSpec st;
      st.name = scalar<std::string>(require(s, "name", prefix, line), prefix + "name", "a name");
      const auto kind_name = scalar<std::string>(require(s, "kind", prefix, line), prefix + "kind", "a kind");
      const auto kind = core::station_kind_from_string(kind_name);
      if (!kind) {
        fail(line_of(s["kind"]), prefix + "kind",
             "unknown kind [" + kind_name + "] (known: charging, inspection, cleaning, loading, parking)");
      }
      st.kind = *kind;
      const auto symbol = scalar<std::string>(require(s, "symbol", prefix, line), prefix + "symbol", "one character");
      if (symbol.size() != 1)
        fail(line_of(s["symbol"]), prefix + "symbol", "expected one character, got [" + symbol + "]");
      st.symbol = symbol[0];
      st.capacity = scalar<int>(require(s, "capacity", prefix, line), prefix + "capacity", "an integer");
      st.gate = cell(require(s, "gate", prefix, line), prefix + "gate");
      st.exit = cell(require(s, "exit", prefix, line), prefix + "exit");
      for (const char* field : {"name", "kind", "symbol", "capacity", "gate", "exit"}) {
        lines_[prefix + field] = line_of(s[field]);
      }
      spec.stations.push_back(st);
    }
    const auto issues = core::Yard::validate(spec);
    if (!issues.empty()) {
      std::string message;
      for (const auto& issue : issues) {
        if (!message.empty()) message += "\n";
        message += source_ + ":" + std::to_string(line_for(issue.key)) + ": " + issue.key + ": " + issue.message;
      }
      throw ConfigError(message);
    }
    return core::Yard::build(spec);
  }

 private:
  int line_for(const std::string& key) const {
    for (std::string k = key; !k.empty();) {
      if (auto it = lines_.find(k); it != lines_.end()) return it->second;
      const auto dot = k.find_last_of('.');
      if (dot == std::string::npos) break;
      k = k.substr(0, dot);
    }
    return 1;
  }

  std::map<std::string, int> lines_;
};

}  // namespace

core::Yard load_yard_text(const std::string& text, const std::string& source_name) {
  return parse_yaml(source_name, [&] { return Loader(source_name).load(text); });
}

core::Yard load_yard_file(const std::string& path) {
  return load_yard_text(read_config_text(path, "yard file"), path);
}

std::string resolve_yard_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  // A folder named like a preset (say `small/` holding results) is no yard file.
  if (fs::exists(name_or_path) && !fs::is_directory(name_or_path)) return name_or_path;
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("YARD_PRESET_DIR")) dirs.emplace_back(env);
  dirs.emplace_back(YARD_SOURCE_PRESET_DIR);
  dirs.emplace_back(YARD_INSTALL_PRESET_DIR);
  for (const auto& dir : dirs) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / (name_or_path + ".yaml");
    if (fs::exists(candidate)) return candidate.string();
  }
  throw ConfigError(name_or_path + ":0: (file): no such yard file or preset (presets: small, medium, large)");
}

}  // namespace yard::config
