#include "yard/agent/embedded_vehicle.hpp"

#include <stdexcept>

#include "yard/agent/vehicle_host.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/transport/builtin.hpp"
#include "yard/transport/lockstep.hpp"
#include "yard/transport/registry.hpp"

namespace yard::agent {

struct EmbeddedVehicle::Impl {
  Options options;
  core::Yard yard;
  std::unique_ptr<transport::Bus> bus;
  std::unique_ptr<VehicleHost> host;
  core::Tick next = 0;
  std::optional<core::VehicleState> last;

  explicit Impl(Options o)
      : options(std::move(o)), yard(config::load_yard_file(config::resolve_yard_path(options.yard_file))) {
    transport::register_builtin_transports();
    if (!transport::transport_features(options.transport).crosses_processes) {
      throw std::runtime_error("transport [" + options.transport + "] cannot reach other processes");
    }
    transport::BusOptions bus_options;
    bus_options.domain_id = options.domain;
    bus_options.profile = options.profile;
    bus = transport::make_bus(options.transport, bus_options);
  }
};

EmbeddedVehicle::EmbeddedVehicle(Options options) : impl_(std::make_unique<Impl>(std::move(options))) {}
EmbeddedVehicle::~EmbeddedVehicle() = default;

void EmbeddedVehicle::join(std::chrono::milliseconds timeout) {
  const auto run = transport::await_run_config(*impl_->bus, timeout);
  if (const auto diff = transport::run_mismatch(run, impl_->yard, std::nullopt, std::nullopt); !diff.empty()) {
    throw std::runtime_error("refusing to run: " + diff);
  }
  VehicleHostConfig config;
  config.first = config.last = impl_->options.vehicle;
  config.policy.policy = run.policy;
  impl_->host = std::make_unique<VehicleHost>(impl_->yard, *impl_->bus, config);
}

bool EmbeddedVehicle::poll() {
  if (!impl_->host) throw std::logic_error("[yard::agent::EmbeddedVehicle::poll] join() first");
  if (impl_->host->finished() || !impl_->host->step(impl_->next)) return false;
  ++impl_->next;
  if (auto s = impl_->host->state_of(impl_->options.vehicle)) impl_->last = s;
  return true;
}

void EmbeddedVehicle::wait(std::chrono::milliseconds timeout) {
  impl_->bus->wait(timeout);
}

bool EmbeddedVehicle::finished() const {
  return impl_->host && impl_->host->finished();
}

std::optional<core::VehicleState> EmbeddedVehicle::state() const {
  return impl_->last;
}

std::string EmbeddedVehicle::describe() const {
  return impl_->bus->describe();
}

}  // namespace yard::agent
