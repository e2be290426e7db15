#pragma once
/// The Fast DDS backend's rotating writers (FastBus::rotate), and every entity of a closing
/// participant, are created and deleted here, one job after another on a thread of its own, off
/// the thread that publishes: Fast DDS can hold either call up for longer than a run gives a
/// tick, or for good (docs/vendor-issues.md, "A writer's deletion races its heartbeat"), and a
/// late writer only delays a rotation, where a blocked publish stops the run. Not thread-safe;
/// one per participant, used from the thread that publishes.

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <boost/asio/thread_pool.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "yard/core/units.hpp"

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
  /// Deletes `writer` of `publisher` after the jobs asked for before, once its readers have
  /// acknowledged its samples or kAcknowledgementPatience has passed (delete_acknowledged).
  void delete_later(eprosima::fastdds::dds::Publisher* publisher, eprosima::fastdds::dds::DataWriter* writer);
  /// Runs `job` on the chores thread after the jobs asked for before.
  void post(std::function<void()> job);
  /// Waits until every job asked for so far is done, for at most `patience`; true when it is.
  bool finish(std::chrono::milliseconds patience);
  /// Leaves the thread and its stuck job to the end of the process, and starts a new one. The
  /// process then ends without Fast DDS's teardown at exit (skip_vendor_teardown_at_exit).
  void abandon();

 private:
  std::unique_ptr<boost::asio::thread_pool> pool_ = std::make_unique<boost::asio::thread_pool>(1);
};

/// How long a writer's deletion waits for its readers' acknowledgements (delete_acknowledged).
inline constexpr std::chrono::seconds kAcknowledgementPatience{2};

/// Waits until the readers matched to each of `writers` have acknowledged all its samples, for
/// at most `patience` in all; true when they have.
bool await_acknowledgements(const std::vector<eprosima::fastdds::dds::DataWriter*>& writers,
                            std::chrono::nanoseconds patience);

/// Deletes `writer` of `publisher` once its readers have acknowledged its samples, or after
/// kAcknowledgementPatience. Fast DDS 2.9 hands a deleted writer's samples back to its pool one
/// at a time, each under the writer's mutex, while the writer's heartbeat and discovery still
/// run (`RTPSWriter::deinit`), and a sample handed back has sequence number 0. A heartbeat
/// sent in between announces the holes of that history as GAPs, counting up from 1 to the
/// next 0, which it never reaches (`StatefulWriter::add_gaps_for_holes_in_history_`): the
/// participant's event thread spins for good and the deletion waits on it (docs/vendor-issues.md,
/// "A writer's deletion races its heartbeat"). A writer whose every sample is acknowledged
/// sends no periodic heartbeat.
void delete_acknowledged(eprosima::fastdds::dds::Publisher* publisher, eprosima::fastdds::dds::DataWriter* writer);

/// Makes the process end at exit before Fast DDS's own teardown runs: that teardown deletes the
/// participants still open, and waits for good on one whose event thread a stuck deletion left
/// spinning. Standard streams are flushed and the exit status kept. Idempotent, thread-safe.
void skip_vendor_teardown_at_exit();

/// How many ticks a state topic's writer serves before a fresh one takes over (see
/// FastBus::rotate). At least the state topics' depth, so that the current and the previous
/// writer together always hold the last kStateQos.depth ticks of every key for late joiners.
inline constexpr core::Tick kWriterTicks = 128;
/// How many ticks before it takes over the next writer is created. A writer counts as matched
/// once it has discovered the readers, but a reader takes the writer's samples only once it has
/// discovered the writer in turn; samples sent before that wait for the next heartbeat's repair.
inline constexpr core::Tick kWriterLeadTicks = kWriterTicks / 2;
/// Readers matched to `writer`; -1 when the query fails.
inline std::int64_t matched_readers_of(eprosima::fastdds::dds::DataWriter* writer) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  return writer->get_publication_matched_status(status) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK
             ? -1
             : status.current_count;
}

/// One step of a state topic's writer rotation at `tick`, for an endpoint `e` with `writer`,
/// `previous`, `next`, `serving_since`, `created`, `topic` and `writer_qos`; true when `e.next`
/// took over (`e.previous` is then the writer it replaced).
///
/// Fast DDS 2.9 leaves single samples behind in a keyed writer's history: a state of a
/// vehicle still in the yard, thousands of ticks older than the 64 its instance keeps, and
/// filed under the right instance (a late joiner sees its key), so keep-last never replaces
/// it. Every heartbeat then announces each sequence number written since as a GAP, and every
/// reader handles those one by one with a system call each: the cost grows with the run
/// until the readers' receive threads fall behind, their socket buffers overflow and ticks
/// stall (docs/vendor-issues.md, "GAPs handled one sequence number at a time"). A fresh
/// writer has a fresh history, so a state topic's writer is replaced every kWriterTicks
/// ticks: the next one is created kWriterLeadTicks ahead and takes over once it has matched
/// as many readers as the current one (its first samples must not wait for discovery); the
/// one it replaces stays for kWriterTicks more, so that late joiners still get the last 64
/// ticks, and is then deleted with whatever it left, the states of the vehicles retired
/// meanwhile included.
template <typename Endpoint>
bool rotate_writer(Endpoint& e, core::Tick tick, WriterChores& chores, eprosima::fastdds::dds::Publisher* publisher) {
  if (e.writer == nullptr) return false;               // not this role's topic: write() says so
  if (tick < e.serving_since) e.serving_since = tick;  // a resend of an earlier tick
  if (tick - e.serving_since < kWriterTicks - kWriterLeadTicks) return false;
  if (e.next == nullptr) e.next = chores.take_or_ask(publisher, e.topic, e.writer_qos, e.created);
  if (e.next == nullptr) return false;  // the current one serves on meanwhile
  if (tick - e.serving_since < kWriterTicks) return false;
  if (matched_readers_of(e.next) < matched_readers_of(e.writer)) return false;
  if (e.previous != nullptr) chores.delete_later(publisher, e.previous);
  e.previous = e.writer;
  e.writer = e.next;
  e.next = nullptr;
  e.serving_since = tick;
  return true;
}

}  // namespace yard::transport::fastdds
