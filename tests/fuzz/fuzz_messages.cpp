// libFuzzer target: validation of received samples. The bytes choose samples of every topic,
// with any field values and any sender, against the small preset; the validator must never
// crash, and what it accepts must hold what planning relies on (right run, known ids, cells
// on the map, paths within bound), whatever came before.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <map>

#include "yard/config/yard_file.hpp"
#include "yard/transport/validation.hpp"

namespace {

using namespace yard;

const core::Yard& small_yard() {
  static const core::Yard yard = config::load_yard_file(YARD_FUZZ_YARD);
  return yard;
}

core::Cell any_cell(FuzzedDataProvider& in) {
  // Mostly near the map, so that the checks past the grid test get exercised.
  return core::Cell{in.ConsumeIntegralInRange<std::int16_t>(-2, 60), in.ConsumeIntegralInRange<std::int16_t>(-2, 40)};
}

core::VehicleState any_state(FuzzedDataProvider& in, std::uint64_t run_id) {
  core::VehicleState s;
  s.vehicle = in.ConsumeIntegralInRange<core::VehicleId>(0, 40);
  s.tick = in.ConsumeIntegralInRange<core::Tick>(-3, 30);
  s.cell = any_cell(in);
  s.status = static_cast<core::VehicleStatus>(in.ConsumeIntegralInRange<std::uint8_t>(0, 9));
  s.station = in.ConsumeIntegral<core::StationId>();
  s.bay = in.ConsumeIntegral<std::int16_t>();
  s.remaining = in.ConsumeIntegral<core::TaskMask>();
  s.completed = in.ConsumeIntegral<std::uint8_t>();
  s.charge_remaining = in.ConsumeIntegral<core::Tick>();
  s.entry_tick = in.ConsumeIntegralInRange<core::Tick>(-1, 30);
  s.trust_micro = in.ConsumeIntegral<std::int32_t>();
  s.status_since = in.ConsumeIntegralInRange<core::Tick>(-1, 30);
  s.assignment = in.ConsumeIntegral<core::StationId>();
  s.entry_request = in.ConsumeIntegral<core::StationId>();
  s.request_since = in.ConsumeIntegralInRange<core::Tick>(-1, 30);
  const auto length = in.ConsumeIntegralInRange<std::size_t>(0, core::kMaxPathLength + 2);
  for (std::size_t i = 0; i < length && in.remaining_bytes() > 0; ++i) s.path.push_back(any_cell(in));
  s.run_id = in.ConsumeBool() ? run_id : in.ConsumeIntegral<std::uint64_t>();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const auto& yard = small_yard();
  core::RunConfig run;
  run.run_id = 4242;
  run.yard_name = yard.name();
  run.yard_hash = yard.hash();
  run.vehicle_capacity = 32;
  transport::MessageValidator validator(yard);
  validator.join(run, 1);
  std::map<core::VehicleId, core::VehicleState> accepted;
  while (in.remaining_bytes() > 0) {
    const transport::SenderId sender = in.ConsumeIntegralInRange<transport::SenderId>(1, 4);
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
      case 0: {
        core::TickMessage t{in.ConsumeIntegralInRange<core::Tick>(-2, 40),
                            in.ConsumeIntegral<std::uint32_t>(),
                            in.ConsumeIntegral<std::uint32_t>(),
                            in.ConsumeIntegral<std::uint32_t>(),
                            in.ConsumeIntegral<std::uint32_t>(),
                            in.ConsumeBool(),
                            in.ConsumeBool() ? run.run_id : in.ConsumeIntegral<std::uint64_t>(),
                            {},
                            {}};
        const auto stale = in.ConsumeIntegralInRange<std::size_t>(0, 6);
        for (std::size_t i = 0; i < stale; ++i) t.stale.push_back(in.ConsumeIntegralInRange<core::VehicleId>(0, 40));
        const auto stale_stations = in.ConsumeIntegralInRange<std::size_t>(0, 4);
        for (std::size_t i = 0; i < stale_stations; ++i) {
          t.stale_stations.push_back(in.ConsumeIntegralInRange<core::StationId>(0, 20));
        }
        if (validator.check(transport::Received<core::TickMessage>{t, sender}) == transport::Verdict::accept) {
          if (sender != 1 || t.run_id != run.run_id) __builtin_trap();
          // An accepted stale list names known vehicles, once each, ascending, no more than expected.
          if (t.stale.size() > t.vehicles_expected) __builtin_trap();
          for (std::size_t i = 0; i < t.stale.size(); ++i) {
            if (t.stale[i] >= run.vehicle_capacity || (i > 0 && t.stale[i] <= t.stale[i - 1])) __builtin_trap();
          }
          for (std::size_t i = 0; i < t.stale_stations.size(); ++i) {
            if (t.stale_stations[i] >= yard.stations().size() ||
                (i > 0 && t.stale_stations[i] <= t.stale_stations[i - 1]))
              __builtin_trap();
          }
          validator.saw_tick(t.tick);
        }
        break;
      }
      case 1: {
        core::ParticipantStatus p;
        p.name = in.ConsumeRandomLengthString(70);
        p.role = static_cast<core::ParticipantRole>(in.ConsumeIntegralInRange<std::uint8_t>(0, 4));
        p.first_vehicle = in.ConsumeIntegralInRange<core::VehicleId>(0, 40);
        p.last_vehicle = in.ConsumeIntegralInRange<core::VehicleId>(0, 40);
        p.tick = in.ConsumeIntegralInRange<core::Tick>(-2, 30);
        p.run_id = in.ConsumeBool() ? run.run_id : in.ConsumeIntegral<std::uint64_t>();
        (void)validator.check(transport::Received<core::ParticipantStatus>{p, sender});
        break;
      }
      case 2: {
        auto s = any_state(in, run.run_id);
        auto it = accepted.find(s.vehicle);
        const core::VehicleState* previous =
            it != accepted.end() && it->second.tick == s.tick - 1 ? &it->second : nullptr;
        if (validator.check(transport::Received<core::VehicleState>{s, sender}, previous, in.ConsumeBool()) ==
            transport::Verdict::accept) {
          if (s.run_id != run.run_id || s.vehicle >= run.vehicle_capacity || s.path.size() > core::kMaxPathLength)
            __builtin_trap();
          if (s.cell != core::kOffRoad && !yard.contains(s.cell)) __builtin_trap();
          for (core::Cell c : s.path) {
            if (c != core::kOffRoad && !yard.drivable(c)) __builtin_trap();
          }
          accepted[s.vehicle] = s;
        }
        break;
      }
      case 3: {
        core::StationStatus st;
        st.station = in.ConsumeIntegralInRange<core::StationId>(0, 40);
        st.tick = in.ConsumeIntegralInRange<core::Tick>(-2, 30);
        st.capacity = in.ConsumeIntegral<std::uint16_t>();
        const auto n = in.ConsumeIntegralInRange<int>(0, 40);
        for (int i = 0; i < n; ++i) {
          st.occupants.push_back(
              {in.ConsumeIntegralInRange<core::VehicleId>(0, 40), in.ConsumeIntegral<std::int16_t>()});
        }
        st.run_id = in.ConsumeBool() ? run.run_id : in.ConsumeIntegral<std::uint64_t>();
        if (validator.check(transport::Received<core::StationStatus>{st, sender}) == transport::Verdict::accept) {
          if (st.station >= yard.stations().size() || st.occupants.size() > yard.station(st.station).bays.size())
            __builtin_trap();
        }
        break;
      }
      case 4: {
        core::Arrival a{in.ConsumeIntegralInRange<core::VehicleId>(0, 40),
                        in.ConsumeIntegralInRange<core::Tick>(-2, 40), in.ConsumeIntegral<core::Tick>(),
                        in.ConsumeIntegral<std::int32_t>(),
                        in.ConsumeBool() ? run.run_id : in.ConsumeIntegral<std::uint64_t>()};
        if (validator.check(transport::Received<core::Arrival>{a, sender}) == transport::Verdict::accept) {
          if (sender != 1 || a.vehicle >= run.vehicle_capacity || a.trust_micro < 0) __builtin_trap();
        }
        break;
      }
      default: {
        core::TaskCompletion c{in.ConsumeIntegralInRange<core::VehicleId>(0, 40), in.ConsumeIntegral<core::StationId>(),
                               in.ConsumeIntegralInRange<core::Tick>(-2, 40),
                               in.ConsumeBool() ? run.run_id : in.ConsumeIntegral<std::uint64_t>()};
        (void)validator.check(transport::Received<core::TaskCompletion>{c, sender});
        break;
      }
    }
  }
  return 0;
}
