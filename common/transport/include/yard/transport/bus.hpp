#pragma once
/// The Bus: the only way participants talk. One Bus is one participant (one DDS
/// participant per process for the DDS backends). Implementations: inproc (this folder),
/// cyclonedds and fastdds (their own folders). Vendor types never appear here.
/// A Bus may be used from one thread at a time; different Bus objects are independent.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "yard/core/hash.hpp"
#include "yard/core/messages.hpp"

namespace yard::transport {

/// Ticks of a participant's own VehicleState after which no late joiner is handed a vehicle
/// it retired (Bus::retire_vehicle): above each backend's history of batches (Cyclone DDS's
/// kLateJoinerBatches, Fast DDS's kStateQos.depth).
inline constexpr core::Tick kTicksAfterRetiring = 320;

/// Who sent a sample, as far as the receiving participant can tell senders apart: for DDS
/// the sending participant's RTPS GUID prefix folded to 64 bits (one value for all its
/// topics, and the same whichever vendor received it), for inproc the sending Bus. 0 means
/// unknown. Not authentication: without DDS Security a participant can still lie about
/// everything it sends, but it cannot send under another participant's id.
using SenderId = std::uint64_t;

/// What a backend reports for a sample whose writer it no longer knows; no participant has it.
inline constexpr SenderId kUnknownSender = 0;

/// The SenderId of a DDS participant from its 12-byte RTPS GUID prefix (FNV-1a; never 0).
inline SenderId sender_from_guid_prefix(const unsigned char* prefix) {
  core::Fnv1a h;
  h.bytes(prefix, 12);
  return h.digest() == 0 ? 1 : h.digest();
}

template <typename T>
struct Received {
  T sample;
  SenderId sender = 0;
};

class Bus {
 public:
  virtual ~Bus() = default;
  Bus() = default;
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  virtual void publish(const core::RunConfig& sample) = 0;
  virtual void publish(const core::TickMessage& sample) = 0;
  virtual void publish(const core::Arrival& sample) = 0;
  virtual void publish(const core::TaskCompletion& sample) = 0;
  virtual void publish(const core::InspectionFailure& sample) = 0;
  virtual void publish(const core::VehicleState& sample) = 0;
  virtual void publish(const core::StationStatus& sample) = 0;
  virtual void publish(const core::ParticipantStatus& sample) = 0;
  /// This participant will publish no more VehicleState of `vehicle` (it left the yard long
  /// enough ago that nobody can still need its last states), so that no late joiner is handed
  /// them. Inproc drops them at once. The DDS backends send states in batches, one instance
  /// per participant (flush), so the vehicle is simply in no batch from then on: a late
  /// joiner gets the newest kLateJoinerBatches batches of each writer (Cyclone DDS), or its
  /// history of kStateQos.depth batches (Fast DDS), so
  /// within kTicksAfterRetiring ticks of batches written at least a millisecond apart the
  /// vehicle is in none of them. Never blocks, and never unregisters a DDS instance
  /// (unregistering hangs Fast DDS 2.9; docs/vendor-issues.md).
  virtual void retire_vehicle(core::VehicleId vehicle) = 0;
  /// Sends the VehicleState and StationStatus samples publish() held back since the last
  /// flush, as one batch sample a topic (VehicleStates of up to kMaxBatchStates states,
  /// StationStatuses of up to kMaxBatchStations statuses; the DDS backends), so that a tick's
  /// states cost a sample per reader, not one per vehicle and reader. A host's ParticipantStatus
  /// of a tick it decided (tick >= 0) is the report of its batch: publishing it flushes, and it
  /// travels inside the batch of its role's topic (yard/transport/batching.hpp), where
  /// receive(ParticipantStatus) finds it as it finds one sent on its own topic; a host's tick is
  /// then one sample per reader. Publishers of states call flush once they have published a
  /// tick's states unless a report follows; wait(), every receive(), settle(), a full batch and
  /// the destructor flush as well. Samples of other topics are never held back.
  virtual void flush() {}

  /// Appends every sample of the topic received since the last call, with its sender, in
  /// the order this participant received them (which callers must never let decide an
  /// outcome).
  virtual void receive(std::vector<Received<core::RunConfig>>& out) = 0;
  virtual void receive(std::vector<Received<core::TickMessage>>& out) = 0;
  virtual void receive(std::vector<Received<core::Arrival>>& out) = 0;
  virtual void receive(std::vector<Received<core::TaskCompletion>>& out) = 0;
  virtual void receive(std::vector<Received<core::InspectionFailure>>& out) = 0;
  virtual void receive(std::vector<Received<core::VehicleState>>& out) = 0;
  virtual void receive(std::vector<Received<core::StationStatus>>& out) = 0;
  virtual void receive(std::vector<Received<core::ParticipantStatus>>& out) = 0;

  /// receive() without the senders.
  template <typename T>
  void take(std::vector<T>& out) {
    std::vector<Received<T>> got;
    receive(got);
    out.reserve(out.size() + got.size());
    for (auto& r : got) out.push_back(std::move(r.sample));
  }

  /// Readers matched to this participant's writers, the least over its topics (a reader of
  /// this participant counts too). A run starts once it reaches the participant count, so
  /// that no volatile event of tick 0 is sent before everyone listens.
  [[nodiscard]] virtual std::size_t matched_readers() const = 0;
  /// Writers matched to this participant's readers, the least over its topics. Discovery is
  /// two one-way matches: a writer may know a reader that does not yet know the writer, and a
  /// reader drops samples from writers it has not matched.
  [[nodiscard]] virtual std::size_t matched_writers() const = 0;

  /// Received samples whose bytes did not decode as their topic's type, dropped by the backend
  /// before they became messages, since this bus was made. Cyclone DDS drops those inside its
  /// own deserializer and reports them nowhere, so its backend (like inproc, which has no
  /// bytes) says 0. Thread-safe.
  [[nodiscard]] virtual std::uint64_t undecodable_samples() const { return 0; }

  /// Blocks until a sample is waiting or `timeout` passes; true if one is waiting.
  virtual bool wait(std::chrono::milliseconds timeout) = 0;
  /// Like wait(), but only a sample on a topic the world alone writes (RunConfig, Tick and
  /// the events: TopicSpec::only_world_writes) ends it before `timeout`; the others stay on
  /// the bus for the next receive(). A host that lacks its next Tick waits so: its peers'
  /// states of the tick before, which come meanwhile, cannot make the tick ready, and waking
  /// for each of them costs every host a thread switch per peer and tick. The default waits
  /// like wait().
  virtual bool wait_for_world(std::chrono::milliseconds timeout) { return wait(timeout); }

  /// Leaves the domain and joins it again as a new participant with the same role, topics,
  /// profile and identity (and, where the backend does it, the same GUID); samples not yet
  /// taken and those written so far are dropped. Meant for a participant that discovery left
  /// short (DiscoveryWatch): Fast DDS 2.9's secure discovery can leave a participant
  /// unauthenticated with some or all others for good (docs/vendor-issues.md). False, with
  /// nothing done, where the backend never needs it. Not thread-safe: no other call may run
  /// on this bus meanwhile.
  virtual bool rejoin() { return false; }

  /// Deletes this participant's readers and creates them again, so that each matches every
  /// writer afresh; samples not yet taken are dropped, and transient-local history comes
  /// again. The participant, its GUID and its writers stay. Meant for a host whose stream of
  /// the world's samples stalled while it joined a run under way (DiscoveryWatch). False,
  /// with nothing done, where the backend never needs it (inproc). Not thread-safe: no other
  /// call may run on this bus meanwhile.
  virtual bool renew_readers() { return false; }

  /// Waits up to `timeout` for every reader matched to this participant's writers to
  /// acknowledge what it wrote; false if some had not by then. For a participant about to
  /// leave whose last samples matter to readers nobody waits for (a monitor reading the final
  /// Tick): a backend may drop what is unacknowledged when its participant is deleted. True at
  /// once where nothing is ever lost so (inproc).
  virtual bool settle(std::chrono::milliseconds timeout) {
    (void)timeout;
    return true;
  }

  /// Transport name as the registry knows it ("inproc", ...).
  [[nodiscard]] virtual std::string transport() const = 0;
  /// One line for the log: profile, domain and QoS this participant runs with.
  [[nodiscard]] virtual std::string describe() const { return transport(); }
};

}  // namespace yard::transport
