#pragma once
/// The Fast DDS backend's rotating writers (FastBus::rotate) are created and deleted here, one
/// job after another on a thread of its own, off the thread that publishes: Fast DDS can hold
/// either call up for longer than a run gives a tick (docs/vendor-issues.md, "A Fast DDS host
/// silent mid-run"), and a late writer only delays a rotation, where a blocked publish stops
/// the run. Not thread-safe; one per participant, used from the thread that publishes.

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <boost/asio/thread_pool.hpp>

#include <chrono>
#include <memory>
#include <mutex>

namespace yard::transport::fastdds {

/// A writer as the chores thread created it, until the bus takes it. Shared with the job that
/// creates it, which may outlive the bus (WriterChores::abandon).
struct CreatedWriter {
  std::mutex mutex;
  eprosima::fastdds::dds::DataWriter* writer = nullptr;
  bool asked = false;  ///< a creation is under way, or done and not taken yet
};

class WriterChores {
 public:
  /// The writer created into `slot`, once there (it leaves the slot); null until then. Asks for
  /// one of `topic` with `qos` on `publisher` when none is under way (again after a failure).
  eprosima::fastdds::dds::DataWriter* take_or_ask(eprosima::fastdds::dds::Publisher* publisher,
                                                  eprosima::fastdds::dds::Topic* topic,
                                                  const eprosima::fastdds::dds::DataWriterQos& qos,
                                                  const std::shared_ptr<CreatedWriter>& slot);
  /// Deletes `writer` of `publisher` after the jobs asked for before.
  void delete_later(eprosima::fastdds::dds::Publisher* publisher, eprosima::fastdds::dds::DataWriter* writer);
  /// Waits until every job asked for so far is done, for at most `patience`; true when it is.
  bool finish(std::chrono::milliseconds patience);
  /// Leaves the thread and its stuck job to the end of the process, and starts a new one.
  void abandon();

 private:
  std::unique_ptr<boost::asio::thread_pool> pool_ = std::make_unique<boost::asio::thread_pool>(1);
};

}  // namespace yard::transport::fastdds
