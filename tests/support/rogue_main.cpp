// yard-rogue: a hostile participant for tests (see rogue.hpp). Joins a live run on the DDS
// bus, and from tick --after-tick on sends one round of every attack per tick until the run
// ends. --blind S instead sends forgeries that need nothing seen for S seconds (a participant
// that cannot read the run: no certificate, another CA); --listen only reads, until the run
// ends. Prints what it sent and heard, one JSON object on stdout.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "rogue.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/process/participant.hpp"
#include "yard/transport/lockstep.hpp"

namespace {

yard::transport::Role role_named(const std::string& name) {
  using yard::transport::Role;
  for (Role r : {Role::world, Role::stations, Role::vehicles, Role::monitor, Role::any}) {
    if (yard::transport::role_name(r) == name) return r;
  }
  throw CLI::ValidationError("--role", "unknown role [" + name + "]");
}

/// What the rogue sent and heard, one JSON object on stdout.
void report(const yard::testing::Rogue& rogue, std::uint64_t rounds) {
  nlohmann::ordered_json out;
  out["rounds"] = rounds;
  out["newest_tick"] = rogue.newest_tick();
  out["senders_heard"] = rogue.senders_heard();
  for (const auto& [kind, count] : rogue.sent()) out["sent"][kind] = count;
  for (const auto& [topic, count] : rogue.heard()) out["heard"][topic] = count;
  std::cout << out.dump() << "\n";
}

/// Publishes blind forgeries every 20 ms for `seconds`, reading all the while.
int attack_blind(yard::testing::Rogue& rogue, yard::transport::Role role, double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::milliseconds(static_cast<std::int64_t>(seconds * 1000.0));
  yard::core::Tick k = 0;
  while (Clock::now() < until) {
    rogue.attack_blind(k++, role);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    rogue.listen();
  }
  report(rogue, static_cast<std::uint64_t>(k));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yard-rogue: publishes forged and malformed samples into a live yardmesh run (tests only)"};
  std::string yard_arg;
  yard::core::Tick after_tick = 10;
  std::uint64_t seed = 1;
  yard::process::ParticipantOptions participant;
  participant.role = yard::transport::Role::any;
  participant.identity = "host-0";
  double blind_seconds = 0.0;
  bool listen_only = false;
  std::string role = "any";
  app.add_option("--yard", yard_arg, "yard file or preset name of the run")->required();
  app.add_option("--blind", blind_seconds, "send forgeries that need nothing seen for this many seconds")
      ->check(CLI::PositiveNumber);
  app.add_flag("--listen", listen_only, "never publish: read the run until it ends");
  app.add_option("--role", role, "the endpoints to open: world, stations, vehicles, monitor or any")
      ->capture_default_str();
  app.add_option("--after-tick", after_tick, "start attacking once this tick is seen")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "draws of the forged cells");
  yard::process::add_participant_options(app, participant);
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("rogue");
  try {
    const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(yard_arg));
    participant.label = "rogue";
    participant.role = role_named(role);
    auto bus = yard::process::open_participant(participant);
    yard::testing::Rogue rogue(yard, *bus, seed);
    using Clock = std::chrono::steady_clock;
    if (blind_seconds > 0.0) return attack_blind(rogue, participant.role, blind_seconds);
    const auto joined_by = Clock::now() + participant.join_timeout;
    auto last_progress = Clock::now();
    yard::core::Tick attacked = -1;
    std::uint64_t rounds = 0;
    yard::transport::DiscoveryWatch watch;
    while (!rogue.run_over()) {
      const auto before = rogue.newest_tick();
      rogue.listen();
      // As yard-view does: a listener some participant never matched joins again; so does one
      // that no other participant's writer has matched at all (before the run, yard-view
      // waits for RunConfig with the same rule).
      const bool alone = bus->matched_writers() == 0;
      if (listen_only && watch.check_heard(*bus, alone || rogue.hears_less_than_run())) log->warn("{}", watch.note());
      const auto now = Clock::now();
      if (rogue.newest_tick() != before) last_progress = now;
      if (rogue.newest_tick() < 0 && now > joined_by) throw std::runtime_error("no run seen on the bus");
      if (rogue.newest_tick() >= 0 && now - last_progress > participant.idle_timeout) {
        throw std::runtime_error("the run stopped at tick " + std::to_string(rogue.newest_tick()));
      }
      if (!listen_only && rogue.newest_tick() >= after_tick && rogue.newest_tick() > attacked && rogue.attack()) {
        attacked = rogue.newest_tick();
        ++rounds;
      }
      bus->wait(std::chrono::milliseconds(2));
    }
    report(rogue, rounds);
    log->info("run over after {} rounds of attacks", rounds);
    return 0;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
