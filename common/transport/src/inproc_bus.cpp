#include "yard/transport/inproc_bus.hpp"

#include "yard/core/hash.hpp"
#include "yard/transport/bounds.hpp"
#include "yard/transport/registry.hpp"
#include "yard/transport/topics.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <tuple>

namespace yard::transport {

namespace {

template <typename T>
using Queue = std::vector<Received<T>>;
using Inbox = std::tuple<Queue<core::RunConfig>, Queue<core::TickMessage>, Queue<core::Arrival>,
                         Queue<core::TaskCompletion>, Queue<core::InspectionFailure>, Queue<core::VehicleState>,
                         Queue<core::StationStatus>, Queue<core::ParticipantStatus>>;

template <typename T>
constexpr bool only_world_writes(const Queue<T>& /*queue*/) {
  return kTopic<T>.only_world_writes();
}

}  // namespace

/// Transient-local history, as the DDS backends keep it (qos.hpp): the last `depth` samples
/// of every instance of RunConfig, VehicleState and StationStatus, handed to late joiners.
template <typename T>
struct History {
  std::map<std::uint64_t, std::deque<Received<T>>> by_key;
  void keep(std::uint64_t key, const Received<T>& sample, int depth) {
    auto& samples = by_key[key];
    samples.push_back(sample);
    while (samples.size() > static_cast<std::size_t>(depth)) samples.pop_front();
  }
  /// Drops what `sender` published for `key` (Bus::retire_vehicle).
  void forget(std::uint64_t key, SenderId sender) {
    auto it = by_key.find(key);
    if (it == by_key.end()) return;
    std::erase_if(it->second, [sender](const auto& r) { return r.sender == sender; });
    if (it->second.empty()) by_key.erase(it);
  }
  void replay(std::vector<Received<T>>& into) const {
    for (const auto& [key, samples] : by_key) into.insert(into.end(), samples.begin(), samples.end());
  }
};

struct InprocNetwork::State {
  InprocOptions options;
  History<core::RunConfig> run_configs;
  History<core::VehicleState> vehicles;
  History<core::StationStatus> stations;
  History<core::ParticipantStatus> participants;
  std::mutex mutex;
  std::condition_variable arrived;
  std::vector<std::shared_ptr<Inbox>> inboxes;
  std::mt19937_64 shuffle{0};
  SenderId last_sender = 0;
};

namespace {

class InprocBus final : public Bus {
 public:
  InprocBus(std::shared_ptr<InprocNetwork> network, InprocNetwork::State& state, std::shared_ptr<Inbox> inbox,
            SenderId self, Role role)
      : network_(std::move(network)), state_(state), inbox_(std::move(inbox)), self_(self), role_(role) {}
  ~InprocBus() override {
    std::lock_guard lock(state_.mutex);
    auto& boxes = state_.inboxes;
    boxes.erase(std::remove(boxes.begin(), boxes.end(), inbox_), boxes.end());
  }

  void publish(const core::RunConfig& s) override {
    check_bounds(s);
    deliver(s);
  }
  void publish(const core::TickMessage& s) override {
    check_bounds(s);
    deliver(s);
  }
  void publish(const core::Arrival& s) override { deliver(s); }
  void publish(const core::TaskCompletion& s) override { deliver(s); }
  void publish(const core::InspectionFailure& s) override { deliver(s); }
  void publish(const core::VehicleState& s) override {
    check_bounds(s);
    deliver(s);
  }
  void publish(const core::StationStatus& s) override {
    check_bounds(s);
    deliver(s);
  }

  void receive(Queue<core::RunConfig>& out) override { collect(out); }
  void receive(Queue<core::TickMessage>& out) override { collect(out); }
  void receive(Queue<core::Arrival>& out) override { collect(out); }
  void receive(Queue<core::TaskCompletion>& out) override { collect(out); }
  void receive(Queue<core::InspectionFailure>& out) override { collect(out); }
  void receive(Queue<core::VehicleState>& out) override { collect(out); }
  void receive(Queue<core::StationStatus>& out) override { collect(out); }
  void receive(Queue<core::ParticipantStatus>& out) override { collect(out); }
  void publish(const core::ParticipantStatus& s) override {
    check_bounds(s);
    deliver(s);
  }
  void retire_vehicle(core::VehicleId vehicle) override {
    std::lock_guard lock(state_.mutex);
    state_.vehicles.forget(vehicle, self_);
  }

  bool wait(std::chrono::milliseconds timeout) override {
    std::unique_lock lock(state_.mutex);
    return state_.arrived.wait_for(lock, timeout, [&] { return pending(); });
  }
  bool wait_for_world(std::chrono::milliseconds timeout) override {
    std::unique_lock lock(state_.mutex);
    return state_.arrived.wait_for(lock, timeout, [&] { return pending_from_world(); });
  }

  [[nodiscard]] std::string transport() const override { return "inproc"; }
  [[nodiscard]] std::size_t matched_readers() const override {
    std::lock_guard lock(state_.mutex);
    return state_.inboxes.size();
  }
  [[nodiscard]] std::size_t matched_writers() const override { return matched_readers(); }

 private:
  template <typename T>
  void deliver(const T& sample) {
    if (!kTopic<T>.written_by(role_)) {
      throw TransportError("[inproc] a " + std::string(role_name(role_)) + " participant does not publish " +
                           kTopic<T>.name);
    }
    {
      std::lock_guard lock(state_.mutex);
      const Received<T> received{sample, self_};
      remember(received);
      for (auto& box : state_.inboxes) std::get<Queue<T>>(*box).push_back(received);
    }
    state_.arrived.notify_all();
  }

  template <typename T>
  void collect(Queue<T>& out) {
    std::lock_guard lock(state_.mutex);
    auto& queue = std::get<Queue<T>>(*inbox_);
    if (state_.options.shuffle_seed) std::shuffle(queue.begin(), queue.end(), state_.shuffle);
    out.insert(out.end(), std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.end()));
    queue.clear();
  }

  void remember(const Received<core::RunConfig>& r) {
    state_.run_configs.keep(r.sample.run_id, r, kTopic<core::RunConfig>.qos.depth);
  }
  void remember(const Received<core::VehicleState>& r) {
    state_.vehicles.keep(r.sample.vehicle, r, kTopic<core::VehicleState>.qos.depth);
  }
  void remember(const Received<core::StationStatus>& r) {
    state_.stations.keep(r.sample.station, r, kTopic<core::StationStatus>.qos.depth);
  }
  void remember(const Received<core::ParticipantStatus>& r) {
    core::Fnv1a key;
    key.text(r.sample.name);
    state_.participants.keep(key.digest(), r, kTopic<core::ParticipantStatus>.qos.depth);
  }
  template <typename T>
  void remember(const Received<T>&) {}  // events are volatile

  bool pending() const {
    return std::apply([](const auto&... queues) { return (!queues.empty() || ...); }, *inbox_);
  }
  bool pending_from_world() const {
    return std::apply([](const auto&... queues) { return ((only_world_writes(queues) && !queues.empty()) || ...); },
                      *inbox_);
  }

  std::shared_ptr<InprocNetwork> network_;  // keeps the shared state alive
  InprocNetwork::State& state_;
  std::shared_ptr<Inbox> inbox_;
  SenderId self_;
  Role role_;
};

}  // namespace

InprocNetwork::InprocNetwork(InprocOptions options) : state_(std::make_unique<State>()) {
  state_->options = options;
  if (options.shuffle_seed) state_->shuffle.seed(*options.shuffle_seed);
}

InprocNetwork::~InprocNetwork() = default;

std::shared_ptr<InprocNetwork> InprocNetwork::create(InprocOptions options) {
  return std::make_shared<InprocNetwork>(options);
}

std::unique_ptr<Bus> InprocNetwork::join(Role role) {
  auto inbox = std::make_shared<Inbox>();
  SenderId self = 0;
  {
    std::lock_guard lock(state_->mutex);
    state_->run_configs.replay(std::get<Queue<core::RunConfig>>(*inbox));
    state_->vehicles.replay(std::get<Queue<core::VehicleState>>(*inbox));
    state_->stations.replay(std::get<Queue<core::StationStatus>>(*inbox));
    state_->participants.replay(std::get<Queue<core::ParticipantStatus>>(*inbox));
    state_->inboxes.push_back(inbox);
    self = ++state_->last_sender;  // participants of one network never share an id
  }
  return std::make_unique<InprocBus>(shared_from_this(), *state_, std::move(inbox), self, role);
}

}  // namespace yard::transport
