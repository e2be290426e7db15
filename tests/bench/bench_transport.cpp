// Transport figures per backend and for the mixed pair: one-way latency of VehicleState
// (half a ping-pong round trip), throughput of VehicleState, one tick's fan-out of 340
// vehicle states from 4 host participants in this process to one reader, and one lockstep
// tick between processes: a Tick out to 4 host processes, their 340 states back. Run it
// inside a private network namespace (see docs/performance.md); profiles come from
// deploy/dds/. The host processes are this program again, started with --fan-out-host.
#include <benchmark/benchmark.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <thread>

#include "yard/transport/builtin.hpp"
#include "yard/transport/registry.hpp"

namespace {

using namespace yard;
using Clock = std::chrono::steady_clock;

// The loopback profile of deploy/dds/, or the file YARD_CYCLONEDDS_PROFILE /
// YARD_FASTDDS_PROFILE names (as for deploy/run-local.sh); host processes inherit both.
std::string profile_for(const std::string& backend) {
  if (backend == "inproc") return "";
  const char* chosen = std::getenv(backend == "fastdds" ? "YARD_FASTDDS_PROFILE" : "YARD_CYCLONEDDS_PROFILE");
  if (chosen != nullptr && *chosen != '\0') return chosen;
  return std::string(YARD_DDS_PROFILE_DIR) + "/" + backend + "-loopback.xml";
}

struct Pair {
  std::shared_ptr<transport::InprocNetwork> network = transport::InprocNetwork::create();
  std::unique_ptr<transport::Bus> open(const std::string& backend) {
    transport::register_builtin_transports();
    transport::BusOptions options;
    options.domain_id = 42;
    options.profile = profile_for(backend);
    options.network = network;
    return transport::make_bus(backend, options);
  }
};

core::VehicleState state(core::VehicleId id, core::Tick tick) {
  core::VehicleState s;
  s.vehicle = id;
  s.tick = tick;
  s.status = core::VehicleStatus::driving;
  for (int i = 0; i < 20; ++i) s.path.push_back(core::Cell{static_cast<std::int16_t>(i), 3});
  return s;
}

// Waits until `bus` has a state of `id` at `tick`; false after 5 s.
bool await(transport::Bus& bus, core::VehicleId id, core::Tick tick) {
  std::vector<core::VehicleState> got;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < deadline) {
    got.clear();
    bus.take(got);
    for (const auto& s : got) {
      if (s.vehicle == id && s.tick == tick) return true;
    }
    bus.wait(std::chrono::milliseconds(1));
  }
  return false;
}

void settle(transport::Bus& a, transport::Bus& b) {
  // Discovery and transient-local replay out of the way before timing.
  for (int i = 0; i < 50 && !(a.matched_readers() >= 2 && b.matched_readers() >= 2); ++i) {
    a.wait(std::chrono::milliseconds(100));
  }
  a.publish(state(1, -1));
  a.flush();
  await(b, 1, -1);
}

void BM_OneWayLatency(benchmark::State& st, std::string from, std::string to) {
  Pair pair;
  auto a = pair.open(from);
  auto b = pair.open(to);
  settle(*a, *b);
  std::vector<double> one_way_us;
  core::Tick t = 0;
  for (auto _ : st) {
    const auto start = Clock::now();
    a->publish(state(1, t));
    a->flush();
    if (!await(*b, 1, t)) st.SkipWithError("ping lost");
    b->publish(state(2, t));
    b->flush();
    if (!await(*a, 2, t)) st.SkipWithError("pong lost");
    one_way_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count() / 2.0);
    ++t;
  }
  std::sort(one_way_us.begin(), one_way_us.end());
  st.counters["p50_us"] = one_way_us[one_way_us.size() / 2];
  st.counters["p99_us"] = one_way_us[static_cast<std::size_t>(0.99 * static_cast<double>(one_way_us.size() - 1))];
}

void BM_Throughput(benchmark::State& st, std::string from, std::string to) {
  Pair pair;
  auto a = pair.open(from);
  auto b = pair.open(to);
  settle(*a, *b);
  constexpr core::VehicleId kBatch = 1000;
  core::Tick t = 0;
  for (auto _ : st) {
    for (core::VehicleId v = 0; v < kBatch; ++v) a->publish(state(100 + v, t));
    a->flush();
    std::set<core::VehicleId> seen;
    std::vector<core::VehicleState> got;
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (seen.size() < kBatch && Clock::now() < deadline) {
      got.clear();
      b->take(got);
      for (const auto& s : got) {
        if (s.tick == t && s.vehicle >= 100) seen.insert(s.vehicle);
      }
      if (seen.size() < kBatch) b->wait(std::chrono::milliseconds(1));
    }
    if (seen.size() < kBatch) st.SkipWithError("samples lost");
    ++t;
  }
  st.SetItemsProcessed(st.iterations() * kBatch);
}

constexpr int kHosts = 4;
constexpr core::VehicleId kVehiclesPerHost = 85;
constexpr core::VehicleId kFirstHostVehicle = 1000;
constexpr std::size_t kHostVehicles = kHosts * kVehiclesPerHost;

core::VehicleId host_vehicle(int host, core::VehicleId v) {
  return kFirstHostVehicle + static_cast<core::VehicleId>(host) * kVehiclesPerHost + v;
}

// Takes the hosts' states of `tick` from `bus` into `seen` until it holds all 340 or `until`.
void collect_host_states(transport::Bus& bus, core::Tick tick, Clock::time_point until,
                         std::set<core::VehicleId>& seen) {
  std::vector<core::VehicleState> got;
  while (seen.size() < kHostVehicles && Clock::now() < until) {
    got.clear();
    bus.take(got);
    for (const auto& s : got) {
      if (s.tick == tick && s.vehicle >= kFirstHostVehicle) seen.insert(s.vehicle);
    }
    if (seen.size() < kHostVehicles) bus.wait(std::chrono::milliseconds(1));
  }
}

// 4 hosts of 85 vehicles each publish their states of one tick; one reader must hold all 340.
void BM_TickFanOut340(benchmark::State& st, std::string backend) {
  Pair pair;
  std::vector<std::unique_ptr<transport::Bus>> hosts;
  for (int i = 0; i < kHosts; ++i) hosts.push_back(pair.open(backend));
  auto reader = pair.open(backend);
  for (int i = 0; i < 50 && reader->matched_readers() < kHosts + 1; ++i) reader->wait(std::chrono::milliseconds(100));
  for (auto& h : hosts) settle(*h, *reader);
  core::Tick t = 0;
  for (auto _ : st) {
    for (int h = 0; h < kHosts; ++h) {
      for (core::VehicleId v = 0; v < kVehiclesPerHost; ++v)
        hosts[static_cast<std::size_t>(h)]->publish(state(host_vehicle(h, v), t));
      hosts[static_cast<std::size_t>(h)]->flush();
    }
    std::set<core::VehicleId> seen;
    collect_host_states(*reader, t, Clock::now() + std::chrono::seconds(10), seen);
    if (seen.size() < kHostVehicles) st.SkipWithError("states lost");
    ++t;
  }
}

std::string host_backend(const std::string& pattern, int host) {
  if (pattern != "mixed") return pattern;
  return host % 2 == 0 ? "cyclonedds" : "fastdds";
}

// One host process: answers every Tick with its 85 vehicles' states of that tick, until the
// final Tick or two minutes. Returns the process's exit code.
int run_fan_out_host(const std::string& backend, int host) {
  Pair pair;
  auto bus = pair.open(backend);
  std::vector<core::TickMessage> ticks;
  std::vector<core::VehicleState> states;
  const auto deadline = Clock::now() + std::chrono::minutes(2);
  while (Clock::now() < deadline) {
    ticks.clear();
    bus->take(ticks);
    // The other hosts' states are taken as a real host takes them; left unread, they would also
    // keep `wait` from ever waiting.
    states.clear();
    bus->take(states);
    for (const auto& tick : ticks) {
      if (tick.final_tick) return 0;
      for (core::VehicleId v = 0; v < kVehiclesPerHost; ++v) bus->publish(state(host_vehicle(host, v), tick.tick));
      bus->flush();
    }
    if (ticks.empty()) bus->wait(std::chrono::milliseconds(1));
  }
  return 1;
}

struct HostProcesses {
  std::vector<pid_t> pids;
  explicit HostProcesses(const std::string& pattern) {
    for (int h = 0; h < kHosts; ++h) {
      std::string backend = host_backend(pattern, h);
      std::string index = std::to_string(h);
      char name[] = "bench_transport";
      char flag[] = "--fan-out-host";
      char* argv[] = {name, flag, backend.data(), index.data(), nullptr};
      pid_t pid = 0;
      if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv, environ) == 0) pids.push_back(pid);
    }
  }
  ~HostProcesses() {
    // Hosts stop at the final Tick; whoever has not within 5 s is killed.
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    for (pid_t pid : pids) {
      int status = 0;
      while (waitpid(pid, &status, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
          std::fprintf(stderr, "bench_transport: host process %d did not stop; killed\n", static_cast<int>(pid));
          kill(pid, SIGKILL);
          waitpid(pid, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }
};

// A Tick out to 4 host processes and their 340 states back: the lockstep's round at the world.
void BM_LockstepTick340FromProcesses(benchmark::State& st, std::string pattern) {
  Pair pair;
  auto world = pair.open(pattern == "mixed" ? "cyclonedds" : pattern);
  HostProcesses hosts(pattern);
  if (hosts.pids.size() != kHosts) {
    st.SkipWithError("cannot start the host processes");
    return;
  }
  // One round: a Tick out, until every host's states of it are back. A Tick a host has not
  // matched yet is lost (volatile), so before timing, tick -1 is sent again every 100 ms until a
  // round completes: then every host has matched the world both ways.
  std::size_t resent_rounds = 0;
  auto round = [&](core::Tick t, std::chrono::milliseconds resend_every, std::chrono::seconds give_up) {
    core::TickMessage tick;
    tick.tick = t;
    std::set<core::VehicleId> seen;
    const auto until = Clock::now() + give_up;
    int sends = 0;
    while (seen.size() < kHostVehicles && Clock::now() < until) {
      world->publish(tick);
      ++sends;
      collect_host_states(*world, t, std::min(until, Clock::now() + resend_every), seen);
    }
    if (seen.size() < kHostVehicles)
      std::fprintf(stderr, "bench_transport: tick %d: %zu of %zu states back\n", t, seen.size(), kHostVehicles);
    if (sends > 1 && t >= 0) ++resent_rounds;
    return seen.size() == kHostVehicles;
  };
  if (!round(-1, std::chrono::milliseconds(100), std::chrono::seconds(30))) {
    st.SkipWithError("the host processes did not answer within 30 s");
    return;
  }
  std::vector<double> tick_ms;
  core::Tick t = 0;
  for (auto _ : st) {
    const auto start = Clock::now();
    // A round stalled for 500 ms is sent again, as the lockstep does (docs/protocol.md, "A lost
    // sample is sent again"); hosts answer every copy of a Tick.
    if (!round(t, std::chrono::milliseconds(500), std::chrono::seconds(10))) {
      st.SkipWithError("states lost");
      break;
    }
    tick_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    ++t;
  }
  core::TickMessage last;
  last.tick = t;
  last.final_tick = true;
  world->publish(last);
  if (tick_ms.empty()) return;
  std::sort(tick_ms.begin(), tick_ms.end());
  st.counters["resent_rounds"] = static_cast<double>(resent_rounds);
  st.counters["p50_ms"] = tick_ms[tick_ms.size() / 2];
  st.counters["p99_ms"] = tick_ms[static_cast<std::size_t>(0.99 * static_cast<double>(tick_ms.size() - 1))];
}

BENCHMARK_CAPTURE(BM_OneWayLatency, inproc, "inproc", "inproc")->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OneWayLatency, cyclonedds, "cyclonedds", "cyclonedds")
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OneWayLatency, fastdds, "fastdds", "fastdds")->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_OneWayLatency, mixed, "cyclonedds", "fastdds")->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Throughput, inproc, "inproc", "inproc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Throughput, cyclonedds, "cyclonedds", "cyclonedds")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Throughput, fastdds, "fastdds", "fastdds")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Throughput, mixed, "cyclonedds", "fastdds")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TickFanOut340, inproc, "inproc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TickFanOut340, cyclonedds, "cyclonedds")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TickFanOut340, fastdds, "fastdds")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepTick340FromProcesses, cyclonedds, "cyclonedds")
    ->Iterations(1000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepTick340FromProcesses, fastdds, "fastdds")->Iterations(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LockstepTick340FromProcesses, mixed, "mixed")->Iterations(1000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--fan-out-host") == 0) return run_fan_out_host(argv[2], std::stoi(argv[3]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
