#pragma once
// What a Fast DDS participant of this backend is set up with, process-wide or per
// participant: the log's destination, the XML profiles, DDS Security, the GUID prefix.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <string>

#include "yard/transport/security.hpp"

namespace yard::transport::fastdds_setup {

/// Fast DDS logs to standard output by default, which is where yardsim --json, yard-view and
/// the other tools print what programs read: a vendor warning there (a refused writer, a
/// failed handshake) makes that output unreadable. Every kind goes to standard error instead.
/// The log is process-wide, so this is done once; thread-safe.
void log_to_stderr();

/// Profiles are process-wide in Fast DDS: loads each file once, before any QoS is read.
/// Thread-safe. Throws TransportError when the file does not load.
void load_profile(const std::string& path);

/// Adds the DDS Security builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC) with the
/// identity's files to `qos`; a plain participant when `files` is not enabled.
void secure(eprosima::fastdds::dds::DomainParticipantQos& qos, const SecurityFiles& files);

/// A random candidate GUID prefix with eProsima's vendor id first, as Fast DDS makes its own.
/// DDS Security derives a secured participant's GUID from its candidate and its identity, so
/// the same candidate gives a participant that rejoins the GUID it had (FastBus::rejoin).
eprosima::fastrtps::rtps::GuidPrefix_t candidate_prefix();

}  // namespace yard::transport::fastdds_setup
