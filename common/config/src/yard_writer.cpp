#include <yaml-cpp/yaml.h>

#include "yard/config/yard_file.hpp"

namespace yard::config {

core::YardSpec yard_spec(const core::Yard& yard) {
  core::YardSpec spec;
  spec.name = yard.name();
  spec.description = yard.description();
  spec.map = yard.map();
  for (const auto& s : yard.stations()) spec.stations.push_back({s.name, s.kind, s.symbol, s.capacity, s.gate, s.exit});
  return spec;
}

std::string yard_text(const core::YardSpec& spec) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << spec.name;
  if (!spec.description.empty()) out << YAML::Key << "description" << YAML::Value << spec.description;
  std::string map;
  for (const auto& row : spec.map) map += row + "\n";
  out << YAML::Key << "map" << YAML::Value << YAML::Literal << map;
  out << YAML::Key << "stations" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : spec.stations) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name << YAML::Key << "kind"
        << YAML::Value << core::to_string(s.kind) << YAML::Key << "symbol" << YAML::Value << std::string(1, s.symbol)
        << YAML::Key << "capacity" << YAML::Value << s.capacity << YAML::Key << "gate" << YAML::Value << YAML::Flow
        << YAML::BeginSeq << s.gate.x << s.gate.y << YAML::EndSeq << YAML::Key << "exit" << YAML::Value << YAML::Flow
        << YAML::BeginSeq << s.exit.x << s.exit.y << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace yard::config
