#pragma once
/// What the DDS backends share about the batch topics (VehicleStates, StationStatuses): what a
/// participant holds back until it flushes (Bus::flush), and what it took from batches but has
/// not handed on yet. A host's tick is one batch sample per reader: its vehicles' or stations'
/// states together with its ParticipantStatus of the tick (the batch's report). Neither class
/// is thread-safe; each belongs to one Bus, which is used from one thread at a time.

#include <iterator>
#include <optional>
#include <utility>
#include <vector>

#include "yard/core/messages.hpp"
#include "yard/transport/bus.hpp"
#include "yard/transport/topics.hpp"

namespace yard::transport {

/// One batch sample's content, vendor-neutral.
template <typename Item>
struct Batch {
  std::vector<Item> items;
  /// The sender's ParticipantStatus of a tick it decided, sent after these items.
  std::optional<core::ParticipantStatus> report;

  [[nodiscard]] bool empty() const { return items.empty() && !report; }
  friend bool operator==(const Batch&, const Batch&) = default;
  /// The tick of the first item, or of the report when there are no items.
  [[nodiscard]] core::Tick tick() const { return items.empty() ? report->tick : items.front().tick; }
};

/// The batch topic that carries the reports of a role's decided ticks: the one a host of that
/// role writes every tick (a vehicle host's VehicleStates, a station host's StationStatuses).
/// Roles that publish no ParticipantStatus carry none.
enum class ReportCarrier { none, vehicle_states, station_statuses };
[[nodiscard]] ReportCarrier report_carrier(Role role);

/// What publish() held back since the last flush.
class Outbox {
 public:
  explicit Outbox(Role role) : carrier_(report_carrier(role)) {}

  /// Holds a sample back; true when its batch is full (kMaxBatchStates, kMaxBatchStations)
  /// and must leave now.
  [[nodiscard]] bool hold(const core::VehicleState& state);
  [[nodiscard]] bool hold(const core::StationStatus& status);
  /// Holds the report of a decided tick (tick >= 0) for the carrier batch, replacing any
  /// earlier one not yet sent; false, holding nothing, for a status that travels on the
  /// ParticipantStatus topic instead: a join (tick -1, a claim late joiners must get from
  /// that topic's history) or one of a role whose batches carry no reports.
  [[nodiscard]] bool hold(const core::ParticipantStatus& status);

  /// The batch to send now, emptied from the outbox; nullopt when there is nothing to send.
  [[nodiscard]] std::optional<Batch<core::VehicleState>> take_vehicle_batch() { return take(vehicles_); }
  [[nodiscard]] std::optional<Batch<core::StationStatus>> take_station_batch() { return take(stations_); }

 private:
  template <typename Item>
  static std::optional<Batch<Item>> take(Batch<Item>& held) {
    if (held.empty()) return std::nullopt;
    return std::exchange(held, {});
  }

  ReportCarrier carrier_;
  Batch<core::VehicleState> vehicles_;
  Batch<core::StationStatus> stations_;
};

/// Samples taken from the batch topics and not handed on yet. A backend's
/// receive(ParticipantStatus) takes both batch topics for the reports they carry and keeps
/// their items here for the next receive() of their type, which in turn keeps the reports of
/// the batches it takes for the next receive(ParticipantStatus). So every report reaches its
/// reader at once, whichever topic it asks for first.
class BatchInbox {
 public:
  void add(Batch<core::VehicleState> batch, SenderId sender) { add(std::move(batch), sender, states_); }
  void add(Batch<core::StationStatus> batch, SenderId sender) { add(std::move(batch), sender, stations_); }

  /// Appends what is kept of the type to `out`, in the order it was taken, and forgets it.
  void hand_over(std::vector<Received<core::VehicleState>>& out) { move_all(states_, out); }
  void hand_over(std::vector<Received<core::StationStatus>>& out) { move_all(stations_, out); }
  void hand_over(std::vector<Received<core::ParticipantStatus>>& out) { move_all(reports_, out); }

  /// True when nothing waits to be handed on (a backend's wait() returns at once otherwise).
  [[nodiscard]] bool empty() const { return states_.empty() && stations_.empty() && reports_.empty(); }
  void clear();

 private:
  template <typename Item>
  void add(Batch<Item> batch, SenderId sender, std::vector<Received<Item>>& items) {
    for (auto& item : batch.items) items.push_back({std::move(item), sender});
    if (batch.report) reports_.push_back({std::move(*batch.report), sender});
  }
  template <typename T>
  static void move_all(std::vector<Received<T>>& from, std::vector<Received<T>>& to) {
    if (to.empty()) {
      to.swap(from);
      return;
    }
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    from.clear();
  }

  std::vector<Received<core::VehicleState>> states_;
  std::vector<Received<core::StationStatus>> stations_;
  std::vector<Received<core::ParticipantStatus>> reports_;
};

}  // namespace yard::transport
