#include "yard/config/policy_file.hpp"

#include "yaml_reader.hpp"
#include "yard/core/messages.hpp"

namespace yard::config {
namespace {

/// Weights of equation (1) are integers of one point each; a million keeps every product
/// of the fixed-point score far inside 64 bits.
constexpr std::int64_t kMaxWeight = 1'000'000;
/// Admission limits count vehicles or bays: far beyond any yard, far inside 32 bits.
constexpr std::int64_t kMaxLimit = 1'000'000;

class PolicyReader : public YamlReader {
 public:
  explicit PolicyReader(std::string source) : YamlReader(std::move(source)) {}

  core::OrchestratedConfig load(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      fail(e.mark.line + 1, "(syntax)", e.msg);
    }
    core::OrchestratedConfig config;
    if (root.IsNull()) return config;  // an empty file: the paper's parameters
    if (!root.IsMap()) fail(1, "(document)", "a policy file is a mapping with keys priority, planning and admission");
    check_keys(root, {"priority", "planning", "admission"}, "");
    if (const auto priority = root["priority"]) read_priority(priority, config.weights);
    if (const auto planning = root["planning"]) read_planning(planning, config);
    if (const auto admission = root["admission"]) read_admission(admission, config.admission);
    return config;
  }

 private:
  void read_priority(const YAML::Node& node, core::PriorityWeights& weights) const {
    if (!node.IsMap()) fail(line_of(node), "priority", "expected a mapping of weights");
    check_keys(node, {"battery", "completed", "overtime", "trust"}, "priority.");
    weight(node, "battery", weights.battery);
    weight(node, "completed", weights.completed);
    weight(node, "overtime", weights.overtime);
    weight(node, "trust", weights.trust);
  }

  void weight(const YAML::Node& map, const char* key, std::int64_t& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    const std::string name = std::string("priority.") + key;
    out = scalar<std::int64_t>(node, name, "an integer weight");
    if (out < 0 || out > kMaxWeight) fail(line_of(node), name, "must be in [0, " + std::to_string(kMaxWeight) + "]");
  }

  void read_planning(const YAML::Node& node, core::OrchestratedConfig& config) const {
    if (!node.IsMap()) fail(line_of(node), "planning", "expected a mapping with horizon and wait_slack");
    check_keys(node, {"horizon", "wait_slack"}, "planning.");
    const auto longest = static_cast<core::Tick>(core::kMaxPathLength) - 1;
    if (const auto h = node["horizon"]) {
      config.horizon = scalar<core::Tick>(h, "planning.horizon", "a number of ticks");
      if (config.horizon < 1 || config.horizon > longest) {
        fail(line_of(h), "planning.horizon", "must be in [1, " + std::to_string(longest) + "] ticks");
      }
    }
    if (const auto w = node["wait_slack"]) {
      config.wait_slack = scalar<core::Tick>(w, "planning.wait_slack", "a number of ticks");
      if (config.wait_slack < 0 || config.wait_slack > config.horizon) {
        fail(line_of(w), "planning.wait_slack", "must be in [0, horizon] (" + std::to_string(config.horizon) + ")");
      }
    }
  }

  void read_admission(const YAML::Node& node, core::AdmissionLimits& limits) const {
    if (!node.IsMap()) fail(line_of(node), "admission", "expected a mapping with max_in_yard and parking_reserve");
    check_keys(node, {"max_in_yard", "parking_reserve"}, "admission.");
    limit(node, "max_in_yard", "a number of vehicles", limits.max_in_yard);
    limit(node, "parking_reserve", "a number of parking bays", limits.parking_reserve);
  }

  void limit(const YAML::Node& map, const char* key, const char* what, std::uint32_t& out) const {
    const YAML::Node node = map[key];
    if (!node) return;
    const std::string name = std::string("admission.") + key;
    const auto value = scalar<std::int64_t>(node, name, what);
    if (value < 0 || value > kMaxLimit) fail(line_of(node), name, "must be in [0, " + std::to_string(kMaxLimit) + "]");
    out = static_cast<std::uint32_t>(value);
  }
};

std::string admission_words(const core::AdmissionLimits& limits) {
  std::string words;
  if (limits.max_in_yard > 0) words += ", at most " + std::to_string(limits.max_in_yard) + " in the yard";
  if (limits.parking_reserve > 0) words += ", " + std::to_string(limits.parking_reserve) + " parking bays kept free";
  return words;
}

}  // namespace

core::OrchestratedConfig load_policy_text(const std::string& text, const std::string& source_name) {
  return parse_yaml(source_name, [&] { return PolicyReader(source_name).load(text); });
}

core::OrchestratedConfig load_policy_file(const std::string& path) {
  return load_policy_text(read_config_text(path, "policy file"), path);
}

void check_parameters_apply(core::PolicyKind policy, const core::OrchestratedConfig& parameters,
                            const std::string& source) {
  if (policy == core::PolicyKind::adaptive || parameters.admission == core::AdmissionLimits{}) return;
  throw ConfigError(source + ": admission: limits act on the adaptive policy's gate only; policy " +
                    core::to_string(policy) + " has none (set them to 0 or leave them out)");
}

std::string describe(const core::OrchestratedConfig& p) {
  return "priority " + std::to_string(p.weights.battery) + "/" + std::to_string(p.weights.completed) + "/" +
         std::to_string(p.weights.overtime) + "/" + std::to_string(p.weights.trust) + ", horizon " +
         std::to_string(p.horizon) + ", wait slack " + std::to_string(p.wait_slack) + admission_words(p.admission);
}

}  // namespace yard::config
