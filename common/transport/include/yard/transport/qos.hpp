#pragma once
/// QoS of every topic, vendor-neutral; each DDS backend maps it to its own QoS objects and
/// the topic table (topics.hpp) gives each topic its QoS and docs/protocol.md explains the choice.

#include <algorithm>
#include <string>

namespace yard::transport {

struct TopicQos {
  bool reliable = true;
  bool transient_local = false;  ///< late joiners get the last samples of every instance
  /// Keep-last depth per instance at writers: what a writer can still repair. Fast DDS also
  /// hands all of it to a late joiner; Cyclone DDS hands a late joiner its durability-service
  /// depth (default 1), the newest sample of each instance.
  int depth = 1;
  /// Keep-last depth per instance at readers. Deeper than the writer's for state topics: all
  /// writers of a key share the reader's history, so a participant that floods a vehicle's
  /// key would otherwise push the real sample out before it is taken.
  int reader_depth = 1;
  [[nodiscard]] constexpr TopicQos for_reader() const {
    return TopicQos{reliable, transient_local, reader_depth, reader_depth};
  }
  /// A monitor's readers (yard-view) keep at least `monitor_depth` samples per key: a monitor
  /// is in no lockstep, so on a machine the run fills it can fall hundreds of ticks behind
  /// between two takes, and a keep-last reader then drops samples nobody sends again.
  [[nodiscard]] constexpr TopicQos for_monitor(int monitor_depth) const {
    const int d = std::max(reader_depth, monitor_depth);
    return TopicQos{reliable, transient_local, d, d};
  }
};

/// VehicleState, StationStatus: the newest states per key matter, and a late joiner needs
/// them. In lockstep a peer is never more than one tick ahead of a slow reader (k+2 needs
/// every state of k+1 first), but paced runs open ticks on the clock: a reader that fell
/// behind, or lost a sample, still needs states its peers sent up to dozens of ticks ago,
/// and a reliable writer can only repair what its history still holds. 64 ticks of history
/// per key is 143 s of yard time at 1x and 0.14 s at 1000x.
inline constexpr TopicQos kStateQos{true, true, 64, 64};
/// RunConfig: one sample for the whole run, there for whoever joins later.
inline constexpr TopicQos kConfigQos{true, true, 1, 8};
/// Tick, Arrival, TaskCompletion, InspectionFailure: every sample matters, only live readers.
inline constexpr TopicQos kEventQos{true, false, 64, 64};
/// A monitor's reader history per key (TopicQos::for_monitor): 1,024 ticks, a second of a run
/// at 1,000 ticks a second.
inline constexpr int kMonitorReaderDepth = 1024;

inline std::string describe(const TopicQos& q) {
  return std::string(q.reliable ? "reliable" : "best-effort") + ", " +
         (q.transient_local ? "transient-local" : "volatile") + ", keep-last " + std::to_string(q.depth) +
         (q.reader_depth != q.depth ? " (readers " + std::to_string(q.reader_depth) + ")" : "");
}

}  // namespace yard::transport

namespace yard::transport {
/// Instances (vehicles, stations) one reader or writer may hold. Fast DDS defaults to 10 and
/// silently drops every key after the 10th, so both DDS backends set it explicitly.
inline constexpr int kMaxInstances = 4096;
/// Fast DDS reliable writers announce their history this often (its default, 3 s, is far
/// too slow to repair a lost sample). Not shorter: Fast DDS 2.9 readers handle the GAPs of
/// each announcement one sequence number at a time (docs/vendor-issues.md), so every
/// announcement costs every reader.
inline constexpr int kHeartbeatMilliseconds = 250;
}  // namespace yard::transport
