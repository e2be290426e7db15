#pragma once
// The QoS of this backend's readers and writers: the topic table's vendor-neutral QoS
// (topics.hpp) laid over the loaded profile's defaults, with the settings Fast DDS 2.9 needs
// made in code (docs/protocol.md, "QoS", and docs/vendor-issues.md give the reasons).

#include <cstdint>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "yard/transport/topics.hpp"

namespace yard::transport::fastdds {

/// The writer QoS of `spec`'s topic, from `publisher`'s default (the profile's data_writer).
eprosima::fastdds::dds::DataWriterQos writer_qos(const eprosima::fastdds::dds::Publisher& publisher,
                                                 const TopicSpec& spec);
/// The reader QoS of `spec`'s topic in a participant of role `role`, from `subscriber`'s default.
eprosima::fastdds::dds::DataReaderQos reader_qos(const eprosima::fastdds::dds::Subscriber& subscriber,
                                                 const TopicSpec& spec, Role role);
/// The heartbeat period of a writer with `qos`, in milliseconds.
std::int64_t heartbeat_milliseconds(const eprosima::fastdds::dds::DataWriterQos& qos);

}  // namespace yard::transport::fastdds
