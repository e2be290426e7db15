#include "run_peers.hpp"

#include <stdexcept>

#include "yard/agent/vehicle_host.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/security.hpp"

namespace yard::sim {
namespace {

using Clock = std::chrono::steady_clock;
/// How long a tick may stall before the world sends its events again (as hosts do, see
/// transport::DriveOptions::resend_after).
constexpr std::chrono::milliseconds kResendAfter{500};

class ProcessPeers final : public RunPeers {
 public:
  ProcessPeers(const RunOptions& options, transport::Bus& world_bus) : options_(options), world_bus_(world_bus) {}

  void start(World& world) override {
    const auto deadline = Clock::now() + options_.start_timeout;
    world.start();  // RunConfig is transient-local: processes joining later still get it
    auto announced_at = Clock::now();
    transport::DiscoveryWatch watch;
    while (!world.all_joined()) {
      if (watch.check(world_bus_, world.most_matched_readers())) {
        announced_at = {};  // the new participant's history is empty: announce at once
        if (options_.on_incident) options_.on_incident("the world: " + watch.note());
      }
      if (Clock::now() - announced_at > kResendAfter) {  // in case a participant lost it
        announced_at = Clock::now();
        world_bus_.publish(world.run_config());
      }
      if (Clock::now() > deadline) {
        throw std::runtime_error("not every station and agent process joined within " +
                                 seconds(options_.start_timeout) + " over " + options_.transport + ": expected " +
                                 std::to_string(options_.external_participants) +
                                 " and all matched both ways, joined: " + world.participants() +
                                 (options_.security.empty() ? "" : std::string("; ") + transport::kSecuredPeersHint));
      }
      world_bus_.wait(std::chrono::milliseconds(10));
    }
  }
  bool step(core::Tick) override { return true; }
  bool finished(World& world, core::Tick) override { return world.all_finished(); }
  void resend() override {}
  void wait(std::chrono::milliseconds timeout) override { world_bus_.wait(timeout); }
  [[nodiscard]] std::string waiting_for(const World& world, core::Tick k) const override {
    const auto missing = world.missing_states(k);
    const auto behind = world.hosts_behind(k);
    return (behind.empty() ? std::string() : "; no word from " + behind) +
           (missing.empty() ? std::string() : "; no state from vehicle(s) " + missing) +
           " (is every yard-agent and yard-station process still running?)";
  }
  void add_to(RunSummary& summary) const override { add_faults(summary.faults, world_bus_); }
  [[nodiscard]] std::chrono::milliseconds resend_after() const override { return kResendAfter; }
  [[nodiscard]] bool measures_ticks() const override { return true; }

 private:
  const RunOptions& options_;
  transport::Bus& world_bus_;
};

std::vector<core::StationId> every_station(const core::Yard& yard) {
  std::vector<core::StationId> all;
  for (std::size_t i = 0; i < yard.stations().size(); ++i) all.push_back(static_cast<core::StationId>(i));
  return all;
}

agent::VehicleHostConfig host_config(const RunOptions& options) {
  agent::VehicleHostConfig host;
  host.policy.policy = options.world.policy;
  host.policy.orchestrated = options.orchestrated;
  host.policy.model = options.world.model;
  host.policy.window_ticks = options.world.window_ticks;
  host.share_plans = options.share_plans;
  return host;
}

class LocalPeers final : public RunPeers {
 public:
  LocalPeers(const core::Yard& yard, const RunOptions& options, transport::Bus& world_bus,
             std::unique_ptr<transport::Bus> station_bus, std::unique_ptr<transport::Bus> vehicle_bus)
      : options_(options),
        world_bus_(world_bus),
        station_bus_(std::move(station_bus)),
        vehicle_bus_(std::move(vehicle_bus)),
        stations_(yard, *station_bus_, every_station(yard)),
        vehicles_(yard, *vehicle_bus_, host_config(options)),
        // In one process over inproc, a round without progress means a sample is lost for good
        // (only fault injection does that): send again at once. Over DDS it may be on its way.
        resend_after_(transport::transport_features(options.transport).needs_network ? std::chrono::milliseconds(0)
                                                                                     : kResendAfter) {}

  /// No event of tick 0 may go out before every participant listens on every topic, and no
  /// reader may still be unaware of a writer it will hear from.
  void start(World& world) override {
    const auto deadline = Clock::now() + options_.start_timeout;
    while (!matched(world_bus_) || !matched(*station_bus_) || !matched(*vehicle_bus_)) {
      if (Clock::now() > deadline) {
        throw std::runtime_error("participants did not discover each other within " + seconds(options_.start_timeout) +
                                 " over " + options_.transport + ": matched readers/writers world " +
                                 counts(world_bus_) + ", stations " + counts(*station_bus_) + ", vehicles " +
                                 counts(*vehicle_bus_) + " of " + std::to_string(kParticipants));
      }
      world_bus_.wait(std::chrono::milliseconds(10));
    }
    world.start();
  }
  bool step(core::Tick k) override {
    if (k != current_) {  // a new tick: both hosts have it still to decide
      current_ = k;
      stations_done_ = vehicles_done_ = false;
    }
    if (!stations_done_) stations_done_ = stations_.step(k);
    if (!vehicles_done_) vehicles_done_ = vehicles_.step(k);
    return stations_done_ && vehicles_done_;
  }
  /// The hosts stop once they have read the Tick after the final one's number.
  bool finished(World&, core::Tick k) override { return step(k + 1); }
  void resend() override {
    stations_.resend();
    vehicles_.resend();
  }
  void wait(std::chrono::milliseconds timeout) override {
    transport::Bus& slowest = !stations_done_ ? *station_bus_ : !vehicles_done_ ? *vehicle_bus_ : world_bus_;
    slowest.wait(timeout);
  }
  [[nodiscard]] std::string waiting_for(const World& world, core::Tick k) const override {
    return std::string(" over ") + options_.transport + ": stations " + (stations_done_ ? "done" : "waiting") +
           ", vehicles " + (vehicles_done_ ? "done" : "waiting") +
           ", missing vehicle states: " + world.missing_states(k) + "; hosts: " + world.participants();
  }
  void add_to(RunSummary& summary) const override {
    summary.replans = vehicles_.replans();
    summary.rejected += stations_.rejections();
    summary.rejected += vehicles_.rejections();
    for (const transport::Bus* bus : {&world_bus_, station_bus_.get(), vehicle_bus_.get()}) {
      add_faults(summary.faults, *bus);
    }
  }
  [[nodiscard]] std::chrono::milliseconds resend_after() const override { return resend_after_; }
  [[nodiscard]] bool measures_ticks() const override { return false; }

 private:
  static constexpr std::size_t kParticipants = 3;
  static bool matched(const transport::Bus& bus) {
    // Every role reads every topic; the writers differ by role (World::all_joined).
    return bus.matched_readers() >= kParticipants && bus.matched_writers() >= 1;
  }
  static std::string counts(const transport::Bus& bus) {
    return std::to_string(bus.matched_readers()) + "/" + std::to_string(bus.matched_writers());
  }

  const RunOptions& options_;
  transport::Bus& world_bus_;
  std::unique_ptr<transport::Bus> station_bus_;
  std::unique_ptr<transport::Bus> vehicle_bus_;
  station::StationHost stations_;
  agent::VehicleHost vehicles_;
  std::chrono::milliseconds resend_after_;
  bool stations_done_ = false;
  bool vehicles_done_ = false;
  core::Tick current_ = -1;  ///< the tick the two flags above are about
};

}  // namespace

std::unique_ptr<RunPeers> local_peers(const core::Yard& yard, const RunOptions& options, transport::Bus& world_bus,
                                      const transport::BusOptions& bus_options) {
  auto open = [&](const char* label, transport::Role role, const char* identity) {
    return transport::make_bus(options.transport, participant_options(options, bus_options, label, role, identity));
  };
  auto stations = open("stations", transport::Role::stations, "stations");
  auto vehicles = open("vehicles", transport::Role::vehicles, "host-0");
  return std::make_unique<LocalPeers>(yard, options, world_bus, std::move(stations), std::move(vehicles));
}

std::unique_ptr<RunPeers> process_peers(const RunOptions& options, transport::Bus& world_bus) {
  return std::make_unique<ProcessPeers>(options, world_bus);
}

void add_faults(transport::FaultCounts& total, const transport::Bus& bus) {
  const auto c = transport::fault_counts(bus);
  total.received += c.received;
  total.dropped += c.dropped;
  total.duplicated += c.duplicated;
  total.reordered += c.reordered;
  total.delayed += c.delayed;
}

std::string seconds(std::chrono::milliseconds d) {
  return std::to_string(d.count() / 1000) + " s";
}

}  // namespace yard::sim
