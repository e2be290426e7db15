#include "yard/station/station_host.hpp"

namespace yard::station {

StationHost::StationHost(const core::Yard& yard, transport::Bus& bus, std::vector<core::StationId> stations)
    : yard_(yard), bus_(bus), inbox_(bus), stations_(std::move(stations)) {
  for (core::StationId id : stations_) {
    core::StationStatus empty;
    empty.station = id;
    empty.tick = -1;
    empty.capacity = static_cast<std::uint16_t>(yard.station(id).capacity);
    last_.push_back(empty);
  }
}

bool StationHost::step(core::Tick k) {
  inbox_.poll();
  const auto tick = inbox_.tick(k);
  if (!tick) return false;
  if (tick->final_tick) {
    finished_ = true;
    return true;
  }
  const auto vehicles = inbox_.vehicle_states(k - 1);
  for (auto& status : last_) {
    status = core::next_station_status(yard_, status.station, status, vehicles, k);
    bus_.publish(status);
  }
  inbox_.forget_before(k);
  return true;
}

}  // namespace yard::station
