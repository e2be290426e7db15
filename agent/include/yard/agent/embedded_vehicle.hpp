#pragma once
/// One vehicle's agent, for embedding in the vehicle's own software. The vehicle's main loop
/// calls poll() as often as it likes; poll() never blocks, and decides and publishes a tick
/// whenever everything that tick needs has arrived. The agent talks DDS through its own
/// participant; no DDS header is visible here. Not thread-safe: use it from one thread.
///
///   yard::agent::EmbeddedVehicle agent({"medium.yaml", 7, "cyclonedds", 0, "cyclonedds-lan.xml"});
///   agent.join(std::chrono::seconds(60));          // the run yardsim publishes
///   while (!agent.finished()) {
///     if (agent.poll()) drive_to(agent.state()->cell);   // one tick decided
///     agent.wait(std::chrono::milliseconds(5));
///   }

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "yard/core/messages.hpp"

namespace yard::agent {

class EmbeddedVehicle {
 public:
  struct Options {
    std::string yard_file;        ///< yard file or preset name: the run's yard
    core::VehicleId vehicle = 0;  ///< the id this vehicle serves
    std::string transport = "cyclonedds";
    int domain = 0;       ///< DDS domain id
    std::string profile;  ///< DDS XML profile, empty for the vendor's defaults
    /// DDS Security: the PKI folder (deploy/security/make-pki.sh) and the identity in it
    /// (empty: vehicle-ID); an empty folder makes a plain participant.
    std::string security;
    std::string identity;
    /// Policy parameters (YAML, docs/policy-file.md), empty for the defaults: the same file
    /// as the run's, or join() refuses it and says what differs.
    std::string policy_file;
  };

  /// Loads the yard and opens the participant. Throws std::runtime_error (bad yard file,
  /// unknown transport, DDS failure) with a message that says which; a bad policy file
  /// throws at join().
  explicit EmbeddedVehicle(Options options);
  ~EmbeddedVehicle();
  EmbeddedVehicle(const EmbeddedVehicle&) = delete;
  EmbeddedVehicle& operator=(const EmbeddedVehicle&) = delete;

  /// Waits for yardsim's RunConfig; throws if none comes within `timeout`, or if the run's
  /// yard or policy parameters differ from this vehicle's.
  void join(std::chrono::milliseconds timeout);
  /// Decides the next tick if its inputs are here; true if it did. Never blocks.
  bool poll();
  /// Blocks until new samples arrive or `timeout` passes. While the next tick lacks the
  /// world's Tick or events, only those end the wait early.
  void wait(std::chrono::milliseconds timeout);
  /// The run is over (yardsim sent its final tick).
  [[nodiscard]] bool finished() const;
  /// This vehicle's latest state: cell (x column, y row), status, planned path; empty until
  /// it has arrived.
  [[nodiscard]] std::optional<core::VehicleState> state() const;
  /// The participant's profile, domain and QoS, for the vehicle's log.
  [[nodiscard]] std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace yard::agent
