// yard-rogue: a hostile participant for tests (see rogue.hpp). Joins a live run on the DDS
// bus, and from tick --after-tick on sends one round of every attack per tick until the run
// ends. Prints what it sent, one JSON object on stdout.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "rogue.hpp"
#include "yard/config/yard_file.hpp"
#include "yard/process/participant.hpp"

int main(int argc, char** argv) {
  CLI::App app{"yard-rogue: publishes forged and malformed samples into a live yardmesh run (tests only)"};
  std::string yard_arg;
  yard::core::Tick after_tick = 10;
  std::uint64_t seed = 1;
  yard::process::ParticipantOptions participant;
  app.add_option("--yard", yard_arg, "yard file or preset name of the run")->required();
  app.add_option("--after-tick", after_tick, "start attacking once this tick is seen")->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "draws of the forged cells");
  yard::process::add_participant_options(app, participant);
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("rogue");
  try {
    const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(yard_arg));
    participant.label = "rogue";
    auto bus = yard::process::open_participant(participant);
    yard::testing::Rogue rogue(yard, *bus, seed);
    using Clock = std::chrono::steady_clock;
    const auto joined_by = Clock::now() + participant.join_timeout;
    auto last_progress = Clock::now();
    yard::core::Tick attacked = -1;
    std::uint64_t rounds = 0;
    while (!rogue.run_over()) {
      const auto before = rogue.newest_tick();
      rogue.listen();
      const auto now = Clock::now();
      if (rogue.newest_tick() != before) last_progress = now;
      if (rogue.newest_tick() < 0 && now > joined_by) throw std::runtime_error("no run seen on the bus");
      if (rogue.newest_tick() >= 0 && now - last_progress > participant.idle_timeout) {
        throw std::runtime_error("the run stopped at tick " + std::to_string(rogue.newest_tick()));
      }
      if (rogue.newest_tick() >= after_tick && rogue.newest_tick() > attacked && rogue.attack()) {
        attacked = rogue.newest_tick();
        ++rounds;
      }
      bus->wait(std::chrono::milliseconds(2));
    }
    nlohmann::ordered_json out;
    out["rounds"] = rounds;
    for (const auto& [kind, count] : rogue.sent()) out["sent"][kind] = count;
    std::cout << out.dump() << "\n";
    log->info("run over after {} rounds of attacks", rounds);
    return 0;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
