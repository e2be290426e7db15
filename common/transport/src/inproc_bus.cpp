#include "yard/transport/inproc_bus.hpp"

#include "yard/core/hash.hpp"
#include "yard/transport/bounds.hpp"
#include "yard/transport/qos.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <tuple>

namespace yard::transport {

namespace {

using Inbox =
    std::tuple<std::vector<core::RunConfig>, std::vector<core::TickMessage>, std::vector<core::Arrival>,
               std::vector<core::TaskCompletion>, std::vector<core::InspectionFailure>, std::vector<core::VehicleState>,
               std::vector<core::StationStatus>, std::vector<core::ParticipantStatus>>;

}  // namespace

/// Transient-local history, as the DDS backends keep it (qos.hpp): the last `depth` samples
/// of every instance of RunConfig, VehicleState and StationStatus, handed to late joiners.
template <typename T>
struct History {
  std::map<std::uint64_t, std::deque<T>> by_key;
  void keep(std::uint64_t key, const T& sample, int depth) {
    auto& samples = by_key[key];
    samples.push_back(sample);
    while (samples.size() > static_cast<std::size_t>(depth)) samples.pop_front();
  }
  void replay(std::vector<T>& into) const {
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
};

namespace {

class InprocBus final : public Bus {
 public:
  InprocBus(std::shared_ptr<InprocNetwork> network, InprocNetwork::State& state, std::shared_ptr<Inbox> inbox)
      : network_(std::move(network)), state_(state), inbox_(std::move(inbox)) {}
  ~InprocBus() override {
    std::lock_guard lock(state_.mutex);
    auto& boxes = state_.inboxes;
    boxes.erase(std::remove(boxes.begin(), boxes.end(), inbox_), boxes.end());
  }

  void publish(const core::RunConfig& s) override {
    check_bounds(s);
    deliver(s);
  }
  void publish(const core::TickMessage& s) override { deliver(s); }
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

  void take(std::vector<core::RunConfig>& out) override { collect(out); }
  void take(std::vector<core::TickMessage>& out) override { collect(out); }
  void take(std::vector<core::Arrival>& out) override { collect(out); }
  void take(std::vector<core::TaskCompletion>& out) override { collect(out); }
  void take(std::vector<core::InspectionFailure>& out) override { collect(out); }
  void take(std::vector<core::VehicleState>& out) override { collect(out); }
  void take(std::vector<core::StationStatus>& out) override { collect(out); }
  void take(std::vector<core::ParticipantStatus>& out) override { collect(out); }
  void publish(const core::ParticipantStatus& s) override {
    check_bounds(s);
    deliver(s);
  }

  bool wait(std::chrono::milliseconds timeout) override {
    std::unique_lock lock(state_.mutex);
    return state_.arrived.wait_for(lock, timeout, [&] { return pending(); });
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
    {
      std::lock_guard lock(state_.mutex);
      remember(sample);
      for (auto& box : state_.inboxes) std::get<std::vector<T>>(*box).push_back(sample);
    }
    state_.arrived.notify_all();
  }

  template <typename T>
  void collect(std::vector<T>& out) {
    std::lock_guard lock(state_.mutex);
    auto& queue = std::get<std::vector<T>>(*inbox_);
    if (state_.options.shuffle_seed) std::shuffle(queue.begin(), queue.end(), state_.shuffle);
    out.insert(out.end(), std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.end()));
    queue.clear();
  }

  void remember(const core::RunConfig& s) { state_.run_configs.keep(s.run_id, s, kConfigQos.depth); }
  void remember(const core::VehicleState& s) { state_.vehicles.keep(s.vehicle, s, kStateQos.depth); }
  void remember(const core::StationStatus& s) { state_.stations.keep(s.station, s, kStateQos.depth); }
  void remember(const core::ParticipantStatus& s) {
    core::Fnv1a key;
    key.text(s.name);
    state_.participants.keep(key.digest(), s, kStateQos.depth);
  }
  template <typename T>
  void remember(const T&) {}  // events are volatile

  bool pending() const {
    return std::apply([](const auto&... queues) { return (!queues.empty() || ...); }, *inbox_);
  }

  std::shared_ptr<InprocNetwork> network_;  // keeps the shared state alive
  InprocNetwork::State& state_;
  std::shared_ptr<Inbox> inbox_;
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

std::unique_ptr<Bus> InprocNetwork::join() {
  auto inbox = std::make_shared<Inbox>();
  {
    std::lock_guard lock(state_->mutex);
    state_->run_configs.replay(std::get<std::vector<core::RunConfig>>(*inbox));
    state_->vehicles.replay(std::get<std::vector<core::VehicleState>>(*inbox));
    state_->stations.replay(std::get<std::vector<core::StationStatus>>(*inbox));
    state_->participants.replay(std::get<std::vector<core::ParticipantStatus>>(*inbox));
    state_->inboxes.push_back(inbox);
  }
  return std::make_unique<InprocBus>(shared_from_this(), *state_, std::move(inbox));
}

}  // namespace yard::transport
