// yard-view: watch a live run from outside it, or replay a trace, in the browser (an HTTP
// server with the page and a JSON API) or in the terminal. docs/view.md is its manual.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <charconv>
#include <csignal>
#include <iostream>
#include <mutex>
#include <thread>

#include "yard/config/yard_file.hpp"
#include "yard/process/participant.hpp"
#include "yard/sim/trace.hpp"
#include "yard/transport/security.hpp"
#include "yard/view/api.hpp"
#include "yard/view/http_server.hpp"
#include "yard/view/live_feed.hpp"
#include "yard/view/page.hpp"
#include "yard/view/terminal.hpp"
#include "yard/view/trace_reader.hpp"

namespace {

namespace core = yard::core;
namespace process = yard::process;
namespace sim = yard::sim;
namespace transport = yard::transport;
namespace view = yard::view;
using Clock = std::chrono::steady_clock;
using view::HttpRequest;
using view::HttpResponse;
using view::HttpRoutes;

struct ViewArgs {
  std::string trace;
  std::string yard;
  std::string bind = "127.0.0.1";
  std::uint16_t port = 8080;
  bool terminal = false;
  std::optional<core::Tick> frame;
  double speed = 60.0;
  process::ParticipantOptions participant;
};

void add_options(CLI::App& app, ViewArgs& a) {
  app.add_option("--trace", a.trace, "replay this trace (yardsim run --trace) instead of joining a live run");
  app.add_option("--yard", a.yard, "live: the run's yard file or preset (default: the preset the run names)");
  app.add_option("--port", a.port, "HTTP port (0: any free one, printed at start)")->capture_default_str();
  app.add_option("--bind", a.bind, "address to serve on; 0.0.0.0 for every interface")->capture_default_str();
  app.add_flag("--terminal", a.terminal, "draw in this terminal (ncurses) instead of serving the page");
  app.add_option("--frame", a.frame, "print the yard at this tick as text and exit (live: once it is reached)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--speed", a.speed, "terminal replay: ticks a second at the start")
      ->check(CLI::Range(1.0, 100'000.0))
      ->capture_default_str();
  process::add_dds_options(app, a.participant);
}

HttpResponse json_reply(unsigned status, const nlohmann::ordered_json& body) {
  return {status, "application/json", body.dump()};
}

HttpResponse error_reply(unsigned status, const std::string& message) {
  return json_reply(status, nlohmann::ordered_json{{"error", message}});
}

/// GET /api/state?t=T: T a tick held, or the newest without it.
HttpResponse state_reply(const view::Timeline& timeline, const HttpRequest& request) {
  core::Tick t = timeline.newest();
  if (const auto it = request.query.find("t"); it != request.query.end()) {
    const auto& text = it->second;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), t);
    if (ec != std::errc() || end != text.data() + text.size()) {
      return error_reply(400, "t must be a tick, a whole number: got \"" + text + "\"");
    }
  }
  try {
    return json_reply(200, view::state_json(timeline, timeline.state_at(t)));
  } catch (const std::out_of_range& e) {
    return error_reply(404, e.what());
  }
}

HttpRoutes routes_for(const view::Timeline& timeline, bool live) {
  HttpRoutes routes;
  routes.get = [&timeline, live](const HttpRequest& request) -> HttpResponse {
    if (request.path == "/api/yard") return json_reply(200, sim::yard_json(timeline.yard()));
    if (request.path == "/api/run") return json_reply(200, view::run_json(timeline, live));
    if (request.path == "/api/state") return state_reply(timeline, request);
    for (const auto& file : view::page_files()) {
      if (file.path == request.path) return {200, std::string(file.content_type), std::string(file.body)};
    }
    return error_reply(404, "nothing at " + request.path +
                                ": the page is at /, the API at /api/yard, /api/run, "
                                "/api/state?t=T and /api/events");
  };
  routes.events_path = "/api/events";
  // Each event: the run and the newest state, whenever a newer tick is held.
  routes.next_event = [&timeline, live](std::int64_t& cursor) -> std::optional<std::string> {
    const core::Tick newest = timeline.newest();
    const bool over = timeline.outcome().has_value();
    const std::int64_t mark = 2 * (static_cast<std::int64_t>(newest) + 1) + (over ? 1 : 0);
    if (newest < 0 || mark <= cursor) return std::nullopt;
    cursor = mark;
    nlohmann::ordered_json event;
    event["run"] = view::run_json(timeline, live);
    event["state"] = view::state_json(timeline, timeline.state_at(newest));
    return event.dump();
  };
  return routes;
}

/// SIGINT and SIGTERM, blocked in every thread from construction on (DDS threads included)
/// and taken by a thread of their own: they exit at once until a view registers how to stop,
/// then set `stop` and call that.
class StopSignals {
 public:
  StopSignals() {
    sigemptyset(&signals_);
    sigaddset(&signals_, SIGINT);
    sigaddset(&signals_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals_, nullptr);
    std::thread([this] { wait(); }).detach();
  }
  std::atomic<bool> stop{false};
  void on_stop(std::function<void()> action) {
    const std::lock_guard lock(mutex_);
    action_ = std::move(action);
  }

 private:
  void wait() {
    int which = 0;
    sigwait(&signals_, &which);
    const std::lock_guard lock(mutex_);
    if (!action_) std::_Exit(128 + which);
    stop = true;
    action_();
  }
  sigset_t signals_{};
  std::mutex mutex_;
  std::function<void()> action_;
};

/// Prints the yard at `tick` once the timeline holds it.
int print_frame(const view::Timeline& timeline, core::Tick tick, const std::atomic<bool>& stop) {
  while (timeline.newest() < tick && !timeline.outcome() && !stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& line : view::text_frame(timeline, timeline.state_at(tick))) std::cout << line << '\n';
  return 0;
}

/// Serves the page and the API (or draws in the terminal) until a signal or 'q'.
int show(view::Timeline& timeline, const ViewArgs& a, bool live, StopSignals& signals, spdlog::logger& log) {
  if (a.frame || a.terminal) {
    signals.on_stop([] {});
    if (a.frame) return print_frame(timeline, *a.frame, signals.stop);
    return view::run_terminal(timeline, live, a.speed, signals.stop);
  }
  view::HttpServer server(a.bind, a.port, routes_for(timeline, live));
  signals.on_stop([&server] { server.stop(); });
  std::cout << "yard-view: serving http://" << a.bind << ":" << server.port() << "/" << std::endl;
  log.info("{} of {} on http://{}:{}/ (Ctrl-C stops)", live ? "live view" : "replay", timeline.yard().name(), a.bind,
           server.port());
  server.run();
  signals.on_stop({});
  return 0;
}

int replay(const ViewArgs& a, StopSignals& signals, spdlog::logger& log) {
  auto timeline = view::read_trace(a.trace);
  log.info("{}: {} vehicles, ticks 0 to {}", a.trace, timeline->vehicle_count(), timeline->newest());
  return show(*timeline, a, false, signals, log);
}

/// The yard of the run: --yard, or the preset the run names.
core::Yard run_yard(const ViewArgs& a, const core::RunConfig& run) {
  const std::string& name = a.yard.empty() ? run.yard_name : a.yard;
  try {
    return yard::config::load_yard_file(yard::config::resolve_yard_path(name));
  } catch (const std::exception& e) {
    if (!a.yard.empty()) throw;
    throw std::runtime_error("the run's yard \"" + run.yard_name + "\" is not a preset here (" + e.what() +
                             "): name its file with --yard");
  }
}

/// Reads the run until it is over or `stop`; the timeline keeps it for the view after that.
void follow(view::LiveFeed& feed, const ViewArgs& a, std::atomic<bool>& stop, spdlog::logger& log) {
  auto progress = Clock::now();
  core::Tick seen = -1;
  bool warned = false;
  while (!stop) {
    if (feed.poll()) {
      const auto end = feed.timeline().outcome();
      log.info("the run is over at tick {}: {}{}{}", end->first, end->second.result,
               end->second.cause.empty() ? "" : ": ", end->second.cause);
      if (feed.incomplete_ticks() > 0) {
        log.warn("{} ticks recorded without every vehicle state (a state still missing {} s after the next tick)",
                 feed.incomplete_ticks(), view::LiveFeed::kGiveUpAfter.count());
      }
      return;
    }
    if (const auto newest = feed.timeline().newest(); newest != seen) {
      seen = newest;
      progress = Clock::now();
      warned = false;
    } else if (!warned && Clock::now() - progress > a.participant.idle_timeout) {
      log.warn("no tick for {} s: the run stopped at tick {}", a.participant.idle_timeout.count() / 1000, seen);
      warned = true;
    }
    std::this_thread::sleep_for(view::LiveFeed::kPollInterval);
  }
}

int live(ViewArgs& a, StopSignals& signals, spdlog::logger& log) {
  a.participant.role = transport::Role::monitor;
  a.participant.label = "view";
  auto bus = process::open_participant(a.participant);
  log.info("waiting for a run on {}", bus->describe());
  transport::Received<core::RunConfig> run;
  try {
    run = transport::await_run_config(*bus, a.participant.join_timeout,
                                      [&log](const std::string& text) { log.warn("{}", text); });
  } catch (const std::runtime_error& e) {
    if (a.participant.security.empty()) throw;
    throw std::runtime_error(std::string(e.what()) + " (" + transport::kSecuredPeersHint + ")");
  }
  auto yard = run_yard(a, run.sample);
  if (const auto diff = transport::run_mismatch(run.sample, yard, std::nullopt, std::nullopt); !diff.empty()) {
    throw std::runtime_error("not the run's yard: " + diff);
  }
  view::LiveFeed feed(*bus, run, std::move(yard));
  feed.on_rejection = [&log](const std::string& line) { log.warn("{}", line); };
  feed.on_rejoin = [&log](const std::string& line) { log.warn("{}", line); };
  std::atomic<bool> done{false};
  std::thread reader([&] { follow(feed, a, done, log); });
  int status = 1;
  try {
    status = show(feed.timeline(), a, true, signals, log);
  } catch (...) {
    done = true;
    reader.join();
    throw;
  }
  done = true;
  reader.join();
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yard-view: watch a live yardmesh run, or replay its trace, in the browser or the terminal"};
  ViewArgs args;
  args.participant.identity = "monitor";
  add_options(app, args);
  CLI11_PARSE(app, argc, argv);
  auto log = spdlog::stderr_color_mt("view");
  StopSignals signals;
  try {
    return args.trace.empty() ? live(args, signals, *log) : replay(args, signals, *log);
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 1;
  }
}
