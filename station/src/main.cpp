// yard-station: station agents as a process. Serves one station (--station NAME, repeatable)
// or all of a yard's (--all) over one DDS participant, for the run yardsim publishes.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "yard/config/yard_file.hpp"
#include "yard/process/participant.hpp"
#include "yard/station/station_host.hpp"

int main(int argc, char** argv) {
  CLI::App app{"yard-station: the stations of a marshaling yard, as one process on the DDS bus"};
  std::string yard_arg;
  std::vector<std::string> names;
  bool all = false;
  yard::process::ParticipantOptions participant;
  participant.role = yard::transport::Role::stations;
  participant.identity = "stations";
  app.add_option("--yard", yard_arg, "yard file or preset name; must be the run's yard")->required();
  auto* one = app.add_option("--station", names, "serve this station (repeatable)");
  auto* every = app.add_flag("--all", all, "serve every station of the yard");
  one->excludes(every);
  yard::process::add_participant_options(app, participant);
  CLI11_PARSE(app, argc, argv);
  try {
    yard::process::finish_fault_options(participant.faults);
  } catch (const CLI::Error& e) {
    return app.exit(e);
  }
  auto log = spdlog::stderr_color_mt("station");
  try {
    if (!all && names.empty())
      throw CLI::ValidationError("--station/--all", "give --all or at least one --station NAME");
    const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(yard_arg));
    std::vector<yard::core::StationId> ids;
    if (all) {
      for (std::size_t i = 0; i < yard.stations().size(); ++i) ids.push_back(static_cast<yard::core::StationId>(i));
    } else {
      for (const auto& name : names) ids.push_back(yard.station_id(name));
    }
    participant.label = "stations";
    for (const auto& name : names) participant.label += " " + name;
    participant.warn = [&log](const std::string& text) { log->warn("{}", text); };
    auto bus = yard::process::open_participant(participant);
    log->info("{}", bus->describe());
    const auto joined = yard::process::join_run(*bus, participant, yard);
    log->info("run {} on yard {}: serving {} station(s)", joined.sample.run_id, joined.sample.yard_name, ids.size());
    yard::station::StationHost host(yard, *bus, ids);
    host.join(joined);
    host.on_rejection([&log](const std::string& line) { log->warn("{}", line); });
    host.on_rejoin([&log](const std::string& line) { log->warn("{}", line); });
    auto drive = yard::process::drive_options(
        participant, *log, [&](yard::core::Tick k) { return host.waiting_for(k); }, [&] { host.resend(); });
    drive.awaits_world = [&](yard::core::Tick k) { return host.awaits_world(k); };
    yard::transport::drive_ticks(
        *bus, [&](yard::core::Tick k) { return host.step(k); }, [&] { return host.finished(); }, drive);
    if (host.first_tick() && *host.first_tick() > 0) {
      log->info("joined the run under way: decided from tick {} on, carrying on from the agreed statuses",
                *host.first_tick());
    }
    log->info("run over; dropped samples: {}", host.rejections().describe());
    return 0;
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const yard::process::RunMismatch& e) {
    log->error("{}", e.what());
    return 2;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
