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
  presence_.role = core::ParticipantRole::stations;
  presence_.name = "stations";
  if (stations_.size() != yard.stations().size()) {
    for (core::StationId id : stations_) presence_.name += " " + yard.station(id).name;
    if (presence_.name.size() > 64) presence_.name = presence_.name.substr(0, 64);
  }
  presence_.tick = -1;
  bus_.publish(presence_);
}

bool StationHost::step(core::Tick k) {
  inbox_.poll();
  if (!inbox_.ready_for(k, 0)) return false;
  const auto tick = inbox_.tick(k);
  if (!inbox_.run_configs().empty()) presence_.run_id = inbox_.run_configs().back().run_id;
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
  presence_.tick = k;
  bus_.publish(presence_);
  return true;
}

}  // namespace yard::station
