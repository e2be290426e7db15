#pragma once
/// Closing a Fast DDS participant: its entities are deleted on a thread of their own, so that a
/// deletion Fast DDS never returns from (docs/vendor-issues.md, "A writer's deletion races its
/// heartbeat") costs the process its teardown and never its end.

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <boost/asio/thread_pool.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <vector>

namespace yard::transport::fastdds {

/// One thread that runs jobs one after another. Not thread-safe; one per participant, used
/// from the thread that closes it.
class TeardownThread {
 public:
  /// Runs `job` on the thread after the jobs asked for before.
  void post(std::function<void()> job);
  /// Waits until every job asked for so far is done, for at most `patience`; true when it is.
  bool finish(std::chrono::milliseconds patience);
  /// Leaves the thread and its stuck job to the end of the process, and starts a new one. The
  /// process then ends without Fast DDS's teardown at exit (skip_vendor_teardown_at_exit).
  void abandon();

 private:
  std::unique_ptr<boost::asio::thread_pool> pool_ = std::make_unique<boost::asio::thread_pool>(1);
};

/// How long deleting writers waits for their readers' acknowledgements first. Fast DDS 2.9
/// hands a deleted writer's samples back to its pool one at a time, each under the writer's
/// mutex, while the writer's heartbeat and discovery still run (`RTPSWriter::deinit`), and a
/// sample handed back has sequence number 0. A heartbeat sent in between announces the holes
/// of that history as GAPs, counting up from 1 to the next 0, which it never reaches
/// (`StatefulWriter::add_gaps_for_holes_in_history_`): the participant's event thread spins for
/// good and the deletion waits on it. A writer whose every sample is acknowledged sends no
/// periodic heartbeat.
inline constexpr std::chrono::seconds kAcknowledgementPatience{2};

/// Waits until the readers matched to each of `writers` have acknowledged all its samples, for
/// at most `patience` in all; true when they have.
bool await_acknowledgements(const std::vector<eprosima::fastdds::dds::DataWriter*>& writers,
                            std::chrono::nanoseconds patience);

/// Makes the process end at exit before Fast DDS's own teardown runs: that teardown deletes the
/// participants still open, and waits for good on one whose event thread a stuck deletion left
/// spinning. Standard streams are flushed and the exit status kept. Idempotent, thread-safe.
void skip_vendor_teardown_at_exit();

}  // namespace yard::transport::fastdds
