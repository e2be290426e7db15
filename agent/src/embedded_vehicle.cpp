#include "yard/agent/embedded_vehicle.hpp"

#include <stdexcept>

#include "yard/agent/vehicle_host.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/process/participant.hpp"

namespace yard::agent {

struct EmbeddedVehicle::Impl {
  Options options;
  process::ParticipantOptions participant;
  core::Yard yard;
  std::unique_ptr<transport::Bus> bus;
  std::unique_ptr<VehicleHost> host;
  core::Tick next = 0;
  std::optional<core::VehicleState> last;
  std::chrono::steady_clock::time_point progressed = std::chrono::steady_clock::now();

  explicit Impl(Options o)
      : options(std::move(o)), yard(config::load_yard_file(config::resolve_yard_path(options.yard_file))) {
    participant.transport = options.transport;
    participant.domain = options.domain;
    participant.profile = options.profile;
    participant.role = transport::Role::vehicles;
    participant.security = options.security;
    participant.identity = options.identity.empty() ? "vehicle-" + std::to_string(options.vehicle) : options.identity;
    participant.policy_file = options.policy_file;
    bus = process::open_participant(participant);
  }
};

EmbeddedVehicle::EmbeddedVehicle(Options options) : impl_(std::make_unique<Impl>(std::move(options))) {}
EmbeddedVehicle::~EmbeddedVehicle() = default;

void EmbeddedVehicle::join(std::chrono::milliseconds timeout) {
  impl_->participant.join_timeout = timeout;
  const auto run = process::join_run(*impl_->bus, impl_->participant, impl_->yard);
  VehicleHostConfig config;
  config.first = config.last = impl_->options.vehicle;
  config.policy.policy = run.sample.policy;
  config.policy.model = run.sample.model;
  config.policy.window_ticks = run.sample.window_ticks;
  config.policy.orchestrated = process::policy_parameters(impl_->participant);
  impl_->host = std::make_unique<VehicleHost>(impl_->yard, *impl_->bus, config);
  impl_->host->join(run);
}

bool EmbeddedVehicle::poll() {
  if (!impl_->host) throw std::logic_error("[yard::agent::EmbeddedVehicle::poll] join() first");
  if (impl_->host->finished()) return false;
  if (!impl_->host->step(impl_->next)) {
    // As yard-agent does (transport::DriveOptions::resend): a stalled tick may be waiting for
    // a sample of ours that a peer lost.
    const auto now = std::chrono::steady_clock::now();
    if (now - impl_->progressed > transport::DriveOptions{}.resend_after) {
      impl_->progressed = now;
      impl_->host->resend();
    }
    return false;
  }
  impl_->progressed = std::chrono::steady_clock::now();
  ++impl_->next;
  if (auto s = impl_->host->state_of(impl_->options.vehicle)) impl_->last = s;
  return true;
}

void EmbeddedVehicle::wait(std::chrono::milliseconds timeout) {
  if (impl_->host && impl_->host->awaits_world(impl_->next)) {
    impl_->bus->wait_for_world(timeout);
  } else {
    impl_->bus->wait(timeout);
  }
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
