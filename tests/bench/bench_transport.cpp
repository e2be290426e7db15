// Transport figures per backend and for the mixed pair: one-way latency of VehicleState
// (half a ping-pong round trip), throughput of VehicleState, and one lockstep tick's fan-out
// of 340 vehicle states from 4 host participants to one reader. Run it inside a private
// network namespace (see docs/performance.md); profiles come from deploy/dds/.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "yard/transport/builtin.hpp"
#include "yard/transport/registry.hpp"

namespace {

using namespace yard;
using Clock = std::chrono::steady_clock;

std::string profile_for(const std::string& backend) {
  if (backend == "inproc") return "";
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
    if (!await(*b, 1, t)) st.SkipWithError("ping lost");
    b->publish(state(2, t));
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

// 4 hosts of 85 vehicles each publish their states of one tick; one reader must hold all 340.
void BM_TickFanOut340(benchmark::State& st, std::string backend) {
  Pair pair;
  std::vector<std::unique_ptr<transport::Bus>> hosts;
  for (int i = 0; i < 4; ++i) hosts.push_back(pair.open(backend));
  auto reader = pair.open(backend);
  for (int i = 0; i < 50 && reader->matched_readers() < 5; ++i) reader->wait(std::chrono::milliseconds(100));
  for (auto& h : hosts) settle(*h, *reader);
  core::Tick t = 0;
  for (auto _ : st) {
    for (int h = 0; h < 4; ++h) {
      for (core::VehicleId v = 0; v < 85; ++v)
        hosts[static_cast<std::size_t>(h)]->publish(state(1000 + static_cast<core::VehicleId>(h) * 85 + v, t));
    }
    std::set<core::VehicleId> seen;
    std::vector<core::VehicleState> got;
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while (seen.size() < 340 && Clock::now() < deadline) {
      got.clear();
      reader->take(got);
      for (const auto& s : got) {
        if (s.tick == t && s.vehicle >= 1000) seen.insert(s.vehicle);
      }
      if (seen.size() < 340) reader->wait(std::chrono::milliseconds(1));
    }
    if (seen.size() < 340) st.SkipWithError("states lost");
    ++t;
  }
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

}  // namespace

BENCHMARK_MAIN();
