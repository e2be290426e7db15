#include "yard/transport/registry.hpp"

#include <map>
#include <mutex>

namespace yard::transport {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, BusFactory> factories;
  Registry() {
    factories["inproc"] = [](const BusOptions& options) -> std::unique_ptr<Bus> {
      if (!options.network) throw TransportError("[yard::transport::make_bus] inproc needs a network to join");
      return options.network->join();
    };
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
  return factory(options);
}

void register_transport(const std::string& name, BusFactory factory) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  r.factories[name] = std::move(factory);
}

}  // namespace yard::transport
