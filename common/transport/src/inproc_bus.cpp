#include "yard/transport/inproc_bus.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <random>
#include <tuple>

namespace yard::transport {

namespace {

using Inbox = std::tuple<std::vector<core::RunConfig>, std::vector<core::TickMessage>, std::vector<core::Arrival>,
                         std::vector<core::TaskCompletion>, std::vector<core::InspectionFailure>,
                         std::vector<core::VehicleState>, std::vector<core::StationStatus>>;

}  // namespace

struct InprocNetwork::State {
  InprocOptions options;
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

  void publish(const core::RunConfig& s) override { deliver(s); }
  void publish(const core::TickMessage& s) override { deliver(s); }
  void publish(const core::Arrival& s) override { deliver(s); }
  void publish(const core::TaskCompletion& s) override { deliver(s); }
  void publish(const core::InspectionFailure& s) override { deliver(s); }
  void publish(const core::VehicleState& s) override { deliver(s); }
  void publish(const core::StationStatus& s) override { deliver(s); }

  void take(std::vector<core::RunConfig>& out) override { collect(out); }
  void take(std::vector<core::TickMessage>& out) override { collect(out); }
  void take(std::vector<core::Arrival>& out) override { collect(out); }
  void take(std::vector<core::TaskCompletion>& out) override { collect(out); }
  void take(std::vector<core::InspectionFailure>& out) override { collect(out); }
  void take(std::vector<core::VehicleState>& out) override { collect(out); }
  void take(std::vector<core::StationStatus>& out) override { collect(out); }

  bool wait(std::chrono::milliseconds timeout) override {
    std::unique_lock lock(state_.mutex);
    return state_.arrived.wait_for(lock, timeout, [&] { return pending(); });
  }

  [[nodiscard]] std::string transport() const override { return "inproc"; }

 private:
  template <typename T>
  void deliver(const T& sample) {
    {
      std::lock_guard lock(state_.mutex);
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
    state_->inboxes.push_back(inbox);
  }
  return std::make_unique<InprocBus>(shared_from_this(), *state_, std::move(inbox));
}

}  // namespace yard::transport
