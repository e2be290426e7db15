#include "yard/station/station_host.hpp"

namespace yard::station {

StationHost::StationHost(const core::Yard& yard, transport::Bus& bus, std::vector<core::StationId> stations)
    : yard_(yard), bus_(bus), inbox_(bus, yard), stations_(std::move(stations)) {
  for (core::StationId id : stations_) {
    core::StationStatus empty;
    empty.station = id;
    empty.tick = -1;
    empty.capacity = static_cast<std::uint16_t>(yard.station(id).capacity);
    last_.push_back(empty);
  }
  core::ParticipantStatus status;
  status.role = core::ParticipantRole::stations;
  status.name = "stations";
  if (stations_.size() != yard.stations().size()) {
    for (core::StationId id : stations_) status.name += " " + yard.station(id).name;
    if (status.name.size() > 64) status.name = status.name.substr(0, 64);
  }
  presence_.emplace(bus_, std::move(status));
}

bool StationHost::step(core::Tick k) {
  inbox_.poll();
  if (!inbox_.ready_for(k, 0)) {
    presence_->report_discovery();
    return false;
  }
  const auto tick = inbox_.tick(k);
  if (tick->final_tick) {
    finished_ = true;
    presence_->decided(k, inbox_.run().run_id);
    return true;
  }
  // Stale vehicles count where they were last agreed to be: a bay stays taken, an admission
  // stays granted, until the vehicle is heard from again.
  const auto vehicles = inbox_.vehicles_for(k);
  for (auto& status : last_) {
    status = core::next_station_status(yard_, status.station, status, vehicles, k);
    status.run_id = inbox_.run().run_id;
    bus_.publish(status);
  }
  sent_.record(last_);
  inbox_.forget_before(k);
  presence_->decided(k, inbox_.run().run_id);
  return true;
}

void StationHost::resend() {
  sent_.resend(bus_);
  presence_->resend();
}

}  // namespace yard::station
