#include "yard/transport/registry.hpp"

#include <cstdlib>
#include <map>
#include <mutex>

namespace yard::transport {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, BusFactory> factories;
  std::map<std::string, TransportFeatures> features;
  Registry() {
    factories["inproc"] = [](const BusOptions& options) -> std::unique_ptr<Bus> {
      if (!options.network) throw TransportError("[yard::transport::make_bus] inproc needs a network to join");
      return options.network->join(options.role);
    };
    features["inproc"] = TransportFeatures{false, true};
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::vector<std::string> available_transports() {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, factory] : r.factories) names.push_back(name);
  return names;
}

std::unique_ptr<Bus> make_bus(const std::string& name, const BusOptions& options) {
  BusFactory factory;
  {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    if (auto it = r.factories.find(name); it != r.factories.end()) factory = it->second;
  }
  if (!factory) {
    std::string list;
    for (const auto& known : available_transports()) list += (list.empty() ? "" : ", ") + known;
    throw TransportError("unknown transport [" + name + "]; available: " + list);
  }
  if (options.security.enabled() && options.domain_id > kMaxSecuredDomain) {
    throw TransportError("[security] a secured participant's domain must be 0-" + std::to_string(kMaxSecuredDomain) +
                         ", not " + std::to_string(options.domain_id));
  }
  auto bus = factory(options);
  if (options.faults.any()) return with_faults(std::move(bus), options.faults, options.label);
  return bus;
}

void register_transport(const std::string& name, BusFactory factory, TransportFeatures features) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  r.factories[name] = std::move(factory);
  r.features[name] = features;
}

TransportFeatures transport_features(const std::string& name) {
  {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    if (auto it = r.features.find(name); it != r.features.end()) return it->second;
  }
  std::string list;
  for (const auto& known : available_transports()) list += (list.empty() ? "" : ", ") + known;
  throw TransportError("unknown transport [" + name + "]; available: " + list);
}

std::string transport_from_environment(const std::string& fallback) {
  const char* value = std::getenv("YARD_TRANSPORT");
  return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

int domain_from_environment(int fallback) {
  const char* value = std::getenv("YARD_DDS_DOMAIN");
  if (value == nullptr || *value == '\0') return fallback;
  char* end = nullptr;
  const long domain = std::strtol(value, &end, 10);
  if (*end != '\0' || domain < 0 || domain > 232) {
    throw TransportError(std::string("YARD_DDS_DOMAIN must be a domain id 0..232, got [") + value + "]");
  }
  return static_cast<int>(domain);
}

}  // namespace yard::transport
