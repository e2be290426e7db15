// Joining a run: DiscoveryWatch (rejoining a participant that discovery left short),
// StallWatch (renewing the readers of one whose stream stalled mid-run), waiting for
// RunConfig, and what differs between a run and this process.
#include <string>

#include "yard/transport/lockstep.hpp"

namespace yard::transport {

bool DiscoveryWatch::check(Bus& bus, std::size_t reported, bool left_behind, Clock::time_point now) {
  const std::size_t readers = bus.matched_readers();
  // A participant's writers always match its own readers, so 1 is alone; a monitor has no
  // writers (0).
  const bool alone = readers <= 1 && bus.matched_writers() == 0;
  const bool behind = reported > readers;
  std::optional<Shortfall> shortfall;
  if (alone)
    shortfall = Shortfall::alone;
  else if (behind)
    shortfall = Shortfall::behind;
  else if (left_behind)
    shortfall = Shortfall::left_behind;
  return rejoin_if_short_for_long(bus, shortfall, now);
}

bool DiscoveryWatch::check_heard(Bus& bus, bool short_of_run, Clock::time_point now) {
  return rejoin_if_short_for_long(bus, short_of_run ? std::optional(Shortfall::unheard) : std::nullopt, now);
}

bool DiscoveryWatch::rejoin_if_short_for_long(Bus& bus, std::optional<Shortfall> shortfall, Clock::time_point now) {
  if (!shortfall) {
    short_since_.reset();
    return false;
  }
  if (!short_since_) short_since_ = now;
  if (now - *short_since_ < after_) return false;
  short_since_ = now;
  // Left behind, the participant is matched well; only what its readers get has stalled.
  const bool renewed = *shortfall == Shortfall::left_behind ? bus.renew_readers() : bus.rejoin();
  if (!renewed) return false;
  last_ = *shortfall;
  ++rejoins_;
  return true;
}

bool StallWatch::check(Bus& bus, core::Tick waiting_for, bool outrun, Clock::time_point now) {
  if (!outrun || waiting_for != tick_) {
    if (waiting_for != tick_) renewals_in_a_row_ = 0;
    tick_ = waiting_for;
    stuck_since_ = outrun ? std::optional(now) : std::nullopt;
    return false;
  }
  if (!stuck_since_) stuck_since_ = now;
  if (now - *stuck_since_ < after_) return false;
  stuck_since_ = now;
  // A stall on the tick a rejoin was for, or on the next, is the new participant's own
  // matching falling short with some peer: renewing readers does not reach that.
  const bool just_rejoined = rejoined_at_ >= 0 && tick_ <= rejoined_at_ + 1;
  if (renewals_before_rejoin_ && (renewals_in_a_row_ >= *renewals_before_rejoin_ || just_rejoined) && bus.rejoin()) {
    renewals_in_a_row_ = 0;
    rejoined_at_ = tick_;
    ++rejoins_;
    rejoined_last_ = true;
    return true;
  }
  if (!bus.renew_readers()) return false;
  ++renewals_in_a_row_;
  ++renewals_;
  rejoined_last_ = false;
  return true;
}

std::string StallWatch::note() const {
  const int times = rejoined_last_ ? rejoins_ : renewals_;
  return "tick " + std::to_string(tick_) + " waited " + std::to_string(after_.count() / 1000) +
         " s for samples that other participants had already decided it from: " +
         (rejoined_last_ ? "joined the domain again, its readers renewed in vain before ("
                         : "opened its readers again (") +
         std::to_string(times) + (times == 1 ? " time)" : " times)");
}

std::string DiscoveryWatch::note() const {
  const char* why = last_ == Shortfall::alone    ? "no other participant had matched this one"
                    : last_ == Shortfall::behind ? "another participant had matched more readers than this one"
                    : last_ == Shortfall::left_behind
                        ? "other participants decided ticks whose Tick never reached this one"
                        : "what this participant heard fell short of what the run announced";
  const char* what = last_ == Shortfall::left_behind ? "opened its readers again" : "joined the domain again";
  return std::string(why) + " for " + std::to_string(after_.count() / 1000) + " s: " + what + " (" +
         std::to_string(rejoins_) + (rejoins_ == 1 ? " time)" : " times)");
}

Received<core::RunConfig> await_run_config(Bus& bus, std::chrono::milliseconds timeout,
                                           const std::function<void(const std::string&)>& on_rejoin) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<Received<core::RunConfig>> configs;
  DiscoveryWatch watch;
  while (true) {
    bus.receive(configs);
    if (!configs.empty()) return configs.back();
    if (watch.check(bus, 0) && on_rejoin) on_rejoin(watch.note());
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("no RunConfig from yardsim on " + bus.transport() + " within " +
                               std::to_string(timeout.count() / 1000) + " s: is yardsim running on this domain?");
    }
    bus.wait(std::chrono::milliseconds(50));
  }
}

std::string run_mismatch(const core::RunConfig& run, const core::Yard& yard, std::optional<core::PolicyKind> policy,
                         std::optional<std::uint64_t> seed) {
  std::string diff;
  auto add = [&](const std::string& what) { diff += (diff.empty() ? "" : "; ") + what; };
  if (run.yard_hash != yard.hash() || run.yard_name != yard.name()) {
    add("yard: the run uses [" + run.yard_name + "] (hash " + std::to_string(run.yard_hash) + "), this process [" +
        yard.name() + "] (hash " + std::to_string(yard.hash()) + ")");
  }
  if (!core::model_defines(run.model, run.policy) || core::to_string(run.model) == std::string("?") ||
      core::to_string(run.policy) == std::string("?")) {
    add("model and policy: the run uses model " + std::to_string(static_cast<int>(run.model)) + " with policy " +
        std::to_string(static_cast<int>(run.policy)) + ", which this build does not define");
  }
  if (policy && *policy != run.policy) {
    add(std::string("policy: the run uses [") + core::to_string(run.policy) + "], this process [" +
        core::to_string(*policy) + "]");
  }
  if (seed && *seed != run.seed) {
    add("seed: the run uses " + std::to_string(run.seed) + ", this process " + std::to_string(*seed));
  }
  return diff;
}

}  // namespace yard::transport
