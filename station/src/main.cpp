// yard-station: station agents as a process. Serves one station (--station NAME, repeatable)
// or all of a yard's (--all) over one DDS participant, for the run yardsim publishes.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "yard/config/yard_file.hpp"
#include "yard/station/station_host.hpp"
#include "yard/transport/builtin.hpp"
#include "yard/transport/lockstep.hpp"
#include "yard/transport/registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"yard-station: the stations of a marshaling yard, as one process on the DDS bus"};
  std::string yard_arg;
  std::vector<std::string> names;
  bool all = false;
  std::string transport = "cyclonedds";
  int domain = 0;
  std::string profile;
  int join_timeout_s = 60;
  int idle_timeout_s = 60;
  app.add_option("--yard", yard_arg, "yard file or preset name; must be the run's yard")->required();
  auto* one = app.add_option("--station", names, "serve this station (repeatable)");
  auto* every = app.add_flag("--all", all, "serve every station of the yard");
  one->excludes(every);
  app.add_option("--transport", transport, "cyclonedds or fastdds")->envname("YARD_TRANSPORT");
  app.add_option("--domain", domain, "DDS domain id")->envname("YARD_DDS_DOMAIN")->check(CLI::Range(0, 232));
  app.add_option("--profile", profile, "DDS XML profile (deploy/dds/)")->envname("YARD_DDS_PROFILE");
  app.add_option("--join-timeout", join_timeout_s, "seconds to wait for yardsim's RunConfig")
      ->check(CLI::PositiveNumber);
  app.add_option("--idle-timeout", idle_timeout_s, "seconds a tick may take before giving up")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("station");
  try {
    if (!all && names.empty())
      throw CLI::ValidationError("--station/--all", "give --all or at least one --station NAME");
    yard::transport::register_builtin_transports();
    const auto yard = yard::config::load_yard_file(yard::config::resolve_yard_path(yard_arg));
    std::vector<yard::core::StationId> ids;
    if (all) {
      for (std::size_t i = 0; i < yard.stations().size(); ++i) ids.push_back(static_cast<yard::core::StationId>(i));
    } else {
      for (const auto& name : names) ids.push_back(yard.station_id(name));
    }
    if (!yard::transport::transport_features(transport).crosses_processes) {
      throw std::runtime_error("transport [" + transport + "] cannot reach other processes");
    }
    yard::transport::BusOptions options;
    options.domain_id = domain;
    options.profile = profile;
    auto bus = yard::transport::make_bus(transport, options);
    log->info("{}", bus->describe());
    const auto run = yard::transport::await_run_config(*bus, std::chrono::seconds(join_timeout_s));
    if (const auto diff = yard::transport::run_mismatch(run, yard, std::nullopt, std::nullopt); !diff.empty()) {
      log->error("refusing to run: {}", diff);
      return 2;
    }
    log->info("run {} on yard {}: serving {} station(s)", run.run_id, run.yard_name, ids.size());
    yard::station::StationHost host(yard, *bus, ids);
    yard::transport::drive_ticks(
        *bus, [&](yard::core::Tick k) { return host.step(k); }, [&] { return host.finished(); },
        std::chrono::seconds(idle_timeout_s));
    log->info("run over");
    return 0;
  } catch (const CLI::Error& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
