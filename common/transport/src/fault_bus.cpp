#include "yard/transport/fault_bus.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <vector>

#include "yard/core/hash.hpp"
#include "yard/transport/topics.hpp"

namespace yard::transport {
namespace {

std::string percent(double share) {
  std::ostringstream out;
  out << share * 100.0 << "%";
  return out.str();
}

/// A stable hash of the label's bytes, the same on every machine and compiler.
std::uint64_t stable_hash(const std::string& text) {
  core::Fnv1a h;
  h.bytes(text.data(), text.size());
  return h.digest();
}

/// A sample held back: released on the next take (reorder) or once `release_tick` was seen.
template <typename T>
struct Held {
  Received<T> sample;
  core::Tick release_tick;  ///< -1: release on the next take
};

class FaultBus final : public Bus {
 public:
  FaultBus(std::unique_ptr<Bus> inner, FaultPlan plan, const std::string& label)
      : inner_(std::move(inner)), plan_(std::move(plan)), random_(plan_.seed ^ stable_hash(label)) {}

  void publish(const core::RunConfig& s) override { inner_->publish(s); }
  void publish(const core::TickMessage& s) override { inner_->publish(s); }
  void publish(const core::Arrival& s) override { inner_->publish(s); }
  void publish(const core::TaskCompletion& s) override { inner_->publish(s); }
  void publish(const core::InspectionFailure& s) override { inner_->publish(s); }
  void publish(const core::VehicleState& s) override { inner_->publish(s); }
  void publish(const core::StationStatus& s) override { inner_->publish(s); }
  void publish(const core::ParticipantStatus& s) override { inner_->publish(s); }
  void retire_vehicle(core::VehicleId vehicle) override { inner_->retire_vehicle(vehicle); }
  void flush() override { inner_->flush(); }

  void receive(std::vector<Received<core::RunConfig>>& out) override { take_with_faults(out, std::get<0>(held_)); }
  void receive(std::vector<Received<core::TickMessage>>& out) override { take_with_faults(out, std::get<1>(held_)); }
  void receive(std::vector<Received<core::Arrival>>& out) override { take_with_faults(out, std::get<2>(held_)); }
  void receive(std::vector<Received<core::TaskCompletion>>& out) override { take_with_faults(out, std::get<3>(held_)); }
  void receive(std::vector<Received<core::InspectionFailure>>& out) override {
    take_with_faults(out, std::get<4>(held_));
  }
  void receive(std::vector<Received<core::VehicleState>>& out) override { take_with_faults(out, std::get<5>(held_)); }
  void receive(std::vector<Received<core::StationStatus>>& out) override { take_with_faults(out, std::get<6>(held_)); }
  void receive(std::vector<Received<core::ParticipantStatus>>& out) override {
    take_with_faults(out, std::get<7>(held_));
  }

  [[nodiscard]] std::size_t matched_readers() const override { return inner_->matched_readers(); }
  [[nodiscard]] std::size_t matched_writers() const override { return inner_->matched_writers(); }
  [[nodiscard]] std::uint64_t undecodable_samples() const override { return inner_->undecodable_samples(); }
  bool rejoin() override {
    if (!inner_->rejoin()) return false;
    if (cutting()) cut_lifted_ = true;
    return true;
  }
  bool renew_readers() override {
    if (!inner_->renew_readers()) return false;
    if (stalling()) stall_lifted_ = true;
    return true;
  }
  bool settle(std::chrono::milliseconds timeout) override { return inner_->settle(timeout); }

  bool wait(std::chrono::milliseconds timeout) override {
    // A sample held for the next take is waiting too; without this every reordered sample
    // would cost a whole wait.
    if (releasable()) return true;
    return inner_->wait(timeout);
  }
  bool wait_for_world(std::chrono::milliseconds timeout) override {
    if (releasable()) return true;
    return inner_->wait_for_world(timeout);
  }

  [[nodiscard]] std::string transport() const override { return inner_->transport(); }
  [[nodiscard]] std::string describe() const override {
    return inner_->describe() + "; injected faults: " + plan_.describe();
  }

  FaultCounts counts;

 private:
  double draw() { return static_cast<double>(random_() >> 11) * 0x1.0p-53; }

  template <typename T>
  void take_with_faults(std::vector<Received<T>>& out, std::deque<Held<T>>& held) {
    std::vector<Received<T>> fresh;
    inner_->receive(fresh);
    if constexpr (std::is_same_v<T, core::TickMessage>) {
      // Time is the newest Tick on the wire, faults or not: a delayed Tick must not stop it.
      for (const auto& t : fresh) newest_tick_ = std::max(newest_tick_, t.sample.tick);
    }
    // Held samples due now go after this take's fresh ones: they arrive late.
    std::vector<Received<T>> due;
    std::erase_if(held, [&](Held<T>& h) {
      if (h.release_tick >= 0 && newest_tick_ < h.release_tick) return false;
      due.push_back(std::move(h.sample));
      return true;
    });
    const double drop_share = drop_of(kTopic<T>.name);
    const bool stalled = std::is_same_v<T, core::VehicleState> && stalling();
    for (auto& sample : fresh) {
      ++counts.received;
      if (stalled || cut_off(sample.sample) || draw() < drop_share) {
        ++counts.dropped;
        continue;
      }
      if (draw() < plan_.duplicate) {
        ++counts.duplicated;
        out.push_back(sample);
      }
      if (plan_.delay_ticks > 0 && draw() < plan_.delay_share) {
        ++counts.delayed;
        held.push_back({std::move(sample), newest_tick_ + plan_.delay_ticks});
        continue;
      }
      if (draw() < plan_.reorder) {
        ++counts.reordered;
        held.push_back({std::move(sample), -1});
        continue;
      }
      out.push_back(std::move(sample));
    }
    for (auto& sample : due) out.push_back(std::move(sample));
  }

  [[nodiscard]] double drop_of(const std::string& topic) const {
    auto it = plan_.drop_by_topic.find(topic);
    return it == plan_.drop_by_topic.end() ? plan_.drop : it->second;
  }

  [[nodiscard]] bool stalling() const {
    return plan_.stall_states_at >= 0 && newest_tick_ >= plan_.stall_states_at && !stall_lifted_;
  }

  template <typename T>
  [[nodiscard]] bool cut_off([[maybe_unused]] const T& sample) const {
    if constexpr (std::is_same_v<T, core::StationStatus>) return cutting();
    if constexpr (std::is_same_v<T, core::ParticipantStatus>) {
      return sample.role == core::ParticipantRole::stations && cutting();
    }
    return false;
  }

  [[nodiscard]] bool cutting() const {
    return plan_.cut_stations_at >= 0 && newest_tick_ >= plan_.cut_stations_at && !cut_lifted_;
  }

  [[nodiscard]] bool releasable() const {
    bool any = false;
    std::apply(
        [&](const auto&... queues) {
          auto check = [&](const auto& queue) {
            for (const auto& h : queue) any = any || h.release_tick < 0 || newest_tick_ >= h.release_tick;
          };
          (check(queues), ...);
        },
        held_);
    return any;
  }

  std::unique_ptr<Bus> inner_;
  FaultPlan plan_;
  std::mt19937_64 random_;
  core::Tick newest_tick_ = -1;
  bool stall_lifted_ = false;  ///< see FaultPlan::stall_states_at
  bool cut_lifted_ = false;    ///< see FaultPlan::cut_stations_at
  std::tuple<std::deque<Held<core::RunConfig>>, std::deque<Held<core::TickMessage>>, std::deque<Held<core::Arrival>>,
             std::deque<Held<core::TaskCompletion>>, std::deque<Held<core::InspectionFailure>>,
             std::deque<Held<core::VehicleState>>, std::deque<Held<core::StationStatus>>,
             std::deque<Held<core::ParticipantStatus>>>
      held_;
};

}  // namespace

bool FaultPlan::any() const {
  return drop > 0.0 || duplicate > 0.0 || reorder > 0.0 || (delay_ticks > 0 && delay_share > 0.0) ||
         stall_states_at >= 0 || cut_stations_at >= 0 ||
         std::any_of(drop_by_topic.begin(), drop_by_topic.end(), [](const auto& e) { return e.second > 0.0; });
}

std::string FaultPlan::describe() const {
  if (!any()) return "none";
  std::string text = "drop " + percent(drop);
  if (!drop_by_topic.empty()) {
    text += " (";
    bool first = true;
    for (const auto& [topic, share] : drop_by_topic) {
      text += (first ? "" : ", ") + topic + " " + percent(share);
      first = false;
    }
    text += ")";
  }
  text += ", duplicate " + percent(duplicate) + ", reorder " + percent(reorder);
  if (delay_ticks > 0) text += ", delay " + percent(delay_share) + " by " + std::to_string(delay_ticks) + " ticks";
  if (stall_states_at >= 0) {
    text += ", VehicleState stalled from tick " + std::to_string(stall_states_at) + " until the readers are renewed";
  }
  if (cut_stations_at >= 0) {
    text += ", the stations host cut off from tick " + std::to_string(cut_stations_at) +
            " until the participant joins the domain again";
  }
  return text + ", seed " + std::to_string(seed);
}

void validate(const FaultPlan& plan) {
  auto rate = [](const std::string& field, double value, bool one_allowed) {
    if (!std::isfinite(value) || value < 0.0 || value > 1.0 || (!one_allowed && value == 1.0)) {
      std::ostringstream out;
      out << field << ": " << value << " is not a share in [0, 1" << (one_allowed ? "]" : ")")
          << (one_allowed ? "" : " (a link that drops everything never delivers)");
      throw std::invalid_argument(out.str());
    }
  };
  rate("drop", plan.drop, false);
  for (const auto& [topic, share] : plan.drop_by_topic) {
    if (std::find(kTopicNames.begin(), kTopicNames.end(), topic) == kTopicNames.end()) {
      std::string known;
      for (std::string_view t : kTopicNames) known += (known.empty() ? "" : ", ") + std::string(t);
      throw std::invalid_argument("drop: unknown topic [" + topic + "]; topics: " + known);
    }
    rate("drop " + topic, share, false);
  }
  rate("duplicate", plan.duplicate, true);
  rate("reorder", plan.reorder, true);
  rate("delay share", plan.delay_share, false);
  if (plan.delay_ticks < 0) throw std::invalid_argument("delay: " + std::to_string(plan.delay_ticks) + " ticks < 0");
  if (plan.stall_states_at < -1) {
    throw std::invalid_argument("stall states at: tick " + std::to_string(plan.stall_states_at) + " < 0");
  }
  if (plan.cut_stations_at < -1) {
    throw std::invalid_argument("cut stations at: tick " + std::to_string(plan.cut_stations_at) + " < 0");
  }
  if (plan.delay_share > 0.0 && plan.delay_ticks == 0) {
    throw std::invalid_argument("delay share: " + percent(plan.delay_share) + " of samples delayed by 0 ticks");
  }
}

std::unique_ptr<Bus> with_faults(std::unique_ptr<Bus> inner, FaultPlan plan, const std::string& label) {
  validate(plan);
  return std::make_unique<FaultBus>(std::move(inner), std::move(plan), label);
}

FaultCounts fault_counts(const Bus& bus) {
  const auto* faulty = dynamic_cast<const FaultBus*>(&bus);
  return faulty == nullptr ? FaultCounts{} : faulty->counts;
}

}  // namespace yard::transport
