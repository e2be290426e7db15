#pragma once
/// Transport backends by name, chosen at run time. An unknown or not-built name is an error
/// that lists the available ones; there is never a silent fallback.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "yard/transport/bus.hpp"
#include "yard/transport/fault_bus.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/security.hpp"

namespace yard::transport {

struct BusOptions {
  int domain_id = 0;                       ///< DDS domain; ignored by inproc
  std::string profile;                     ///< DDS profile file; ignored by inproc
  std::shared_ptr<InprocNetwork> network;  ///< inproc: the network to join (required)
  /// Faults injected into what this participant receives (none by default); `label` names
  /// the participant so that each draws its own. See fault_bus.hpp.
  FaultPlan faults;
  std::string label = "participant";
  /// DDS backends open a writer for each topic the role writes and a reader for each it
  /// reads (topics.hpp); publishing another topic is a TransportError. Ignored by inproc.
  Role role = Role::any;
  /// DDS Security identity (security.hpp); not enabled: a plain participant. Ignored by inproc.
  SecurityFiles security;
};

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using BusFactory = std::function<std::unique_ptr<Bus>(const BusOptions&)>;

/// What a backend can do; ask this, never the backend's name.
struct TransportFeatures {
  bool crosses_processes = false;  ///< participants in different processes can talk
  bool needs_network = false;      ///< inproc: BusOptions::network must be given
};

/// Names of every backend built into this binary, sorted.
std::vector<std::string> available_transports();
/// Throws TransportError("unknown transport [x]; available: a, b") for other names. Wraps
/// the bus in fault injection when `options.faults` asks for any.
std::unique_ptr<Bus> make_bus(const std::string& name, const BusOptions& options);
/// Backends register themselves here (the DDS ones from their own libraries).
void register_transport(const std::string& name, BusFactory factory, TransportFeatures features);
/// Throws TransportError for unknown names, like make_bus.
TransportFeatures transport_features(const std::string& name);
/// The name chosen by the environment (YARD_TRANSPORT), or `fallback` when it is unset.
std::string transport_from_environment(const std::string& fallback);
/// The DDS domain id from YARD_DDS_DOMAIN, or `fallback`; throws TransportError if malformed.
int domain_from_environment(int fallback);

}  // namespace yard::transport
