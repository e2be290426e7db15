#include "endpoint_qos.hpp"

#include "yard/transport/qos.hpp"

namespace yard::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;

template <typename Qos>
void apply(Qos& qos, const TopicQos& q) {
  qos.reliability().kind = q.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = q.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = q.depth;
  qos.resource_limits().max_instances = kMaxInstances;
  qos.resource_limits().max_samples_per_instance = q.depth;
  qos.resource_limits().max_samples = kMaxInstances * q.depth;
  // Data sharing (Fast DDS's shared-memory delivery between processes of one host, on by
  // default for bounded types) goes around the network: packet loss injected below DDS never
  // reaches it, and with it medium-yard runs in processes stalled. Every sample goes by UDP.
  qos.data_sharing().off();
}

/// A batch's bound (MAX_BATCH states of MAX_PATH cells, MAX_STATIONS statuses of MAX_OCCUPANTS
/// bays) is hundreds of kilobytes or more, most batches a few, and Fast DDS's default policy
/// preallocates payloads at the bound.
template <typename Qos>
void size_payloads(Qos& qos, const TopicSpec& spec) {
  if (spec.batch != nullptr)
    qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

}  // namespace

dds::DataWriterQos writer_qos(const dds::Publisher& publisher, const TopicSpec& spec) {
  dds::DataWriterQos qos = publisher.get_default_datawriter_qos();
  apply(qos, spec.qos);
  // A profile's data_writer <times><heartbeatPeriod> wins, for whoever tunes it for their
  // network; otherwise Fast DDS's own 3 s default becomes kHeartbeatMilliseconds.
  auto& heartbeat = qos.reliable_writer_qos().times.heartbeatPeriod;
  if (heartbeat == dds::DataWriterQos().reliable_writer_qos().times.heartbeatPeriod) {
    heartbeat = eprosima::fastrtps::Duration_t(0, static_cast<std::uint32_t>(kHeartbeatMilliseconds) * 1'000'000U);
  }
  // Synchronous writers (Fast DDS's default): each sample goes out from the writing thread.
  // Fast DDS 2.9's asynchronous writers send more datagrams, not fewer, and their sending
  // thread can deadlock on an acknowledged unregistration (docs/vendor-issues.md).
  qos.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  size_payloads(qos, spec);
  return qos;
}

dds::DataReaderQos reader_qos(const dds::Subscriber& subscriber, const TopicSpec& spec, Role role) {
  dds::DataReaderQos qos = subscriber.get_default_datareader_qos();
  apply(qos, spec.reader_qos(role));
  size_payloads(qos, spec);
  return qos;
}

std::int64_t heartbeat_milliseconds(const dds::DataWriterQos& qos) {
  const auto& heartbeat = qos.reliable_writer_qos().times.heartbeatPeriod;
  return heartbeat.seconds * 1000 + static_cast<std::int64_t>(heartbeat.nanosec / 1'000'000U);
}

}  // namespace yard::transport::fastdds
