#include "yard/station/station_host.hpp"

#include <algorithm>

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
  agreed_.resize(last_.size());
  core::ParticipantStatus status;
  status.role = core::ParticipantRole::stations;
  status.name = "stations";
  if (stations_.size() != yard.stations().size()) {
    for (core::StationId id : stations_) status.name += " " + yard.station(id).name;
    if (status.name.size() > 64) status.name = status.name.substr(0, 64);
  }
  presence_.emplace(bus_, std::move(status));
}

void StationHost::report_waiting(core::Tick waiting_for) {
  if (presence_->report_waiting(inbox_, waiting_for) && on_rejoin_) on_rejoin_(presence_->rejoin_note());
}

bool StationHost::step(core::Tick k) {
  if (start_ && k < *start_) return true;  // before this host joined
  inbox_.poll();
  if (!start_) {
    const auto first = inbox_.first_tick();
    if (!first) {
      report_waiting(k);
      return false;
    }
    // As for a vehicle host (agent::VehicleHost::step): a later first tick means a restart,
    // and the first whole tick is the next one.
    start_ = *first == 0 ? 0 : *first + 1;
    // Seeing the run begin, it knows what everyone agrees on before any status: empty.
    if (*start_ == 0) agreed_.assign(last_.begin(), last_.end());
    if (k < *start_) return true;
  }
  lacking_.clear();
  // Joining under way, a tick it cannot decide yet is one the run may have left behind: the
  // next one will do, and what this one showed is kept (as agreed) for it.
  const bool joining = k == *start_ && k > 0;
  auto not_yet = [&] {
    if (joining && inbox_.tick(k + 1)) {
      inbox_.forget_before(k);
      start_ = k + 1;
      return true;
    }
    report_waiting(k);
    return false;
  };
  if (!inbox_.ready_for(k, 0)) return not_yet();
  const auto tick = inbox_.tick(k);
  if (tick->final_tick) {
    finished_ = true;
    presence_->decided(k, inbox_.run().run_id);
    return true;
  }
  // Each status follows the one everyone decided tick k from: this host's own of k-1, or,
  // when Tick k lists the station as stale (paced runs), the last agreed one, so that the
  // admissions everyone saw and this host's next status never disagree.
  const auto& stale = tick->stale_stations;
  std::vector<core::StationStatus> previous;
  previous.reserve(last_.size());
  const auto seen = joining ? inbox_.stations_for(k) : std::vector<core::StationStatus>{};
  for (std::size_t i = 0; i < last_.size(); ++i) {
    const auto id = last_[i].station;
    if (std::binary_search(stale.begin(), stale.end(), id)) {
      if (!agreed_[i]) agreed_[i] = inbox_.stopped_status(id);  // restarted: yardsim kept it
      if (!agreed_[i]) {  // yardsim stops a silent station only after --stop-after
        lacking_ = "yardsim's last agreed status of stale station " + yard_.station(id).name;
        return not_yet();
      }
      previous.push_back(*agreed_[i]);
      continue;
    }
    if (joining) {
      // Heard from in time while this host was not deciding: another host of these stations
      // is alive, and its status is the one everyone used.
      auto it = std::find_if(seen.begin(), seen.end(), [id](const auto& s) { return s.station == id; });
      if (it == seen.end()) {
        lacking_ = "the status of tick " + std::to_string(k - 1) + " of station " + yard_.station(id).name;
        return not_yet();
      }
      agreed_[i] = *it;
    } else {
      agreed_[i] = last_[i];
    }
    previous.push_back(*agreed_[i]);
  }
  // Stale vehicles count where they were last agreed to be: a bay stays taken, an admission
  // stays granted, until the vehicle is heard from again.
  const auto vehicles = inbox_.vehicles_for(k);
  for (std::size_t i = 0; i < last_.size(); ++i) {
    last_[i] = core::next_station_status(yard_, last_[i].station, previous[i], vehicles, k);
    last_[i].run_id = inbox_.run().run_id;
    bus_.publish(last_[i]);
  }
  sent_.record(last_);
  inbox_.forget_before(k);
  presence_->decided(k, inbox_.run().run_id);  // the statuses leave with it, one batch sample (Bus::flush)
  return true;
}

std::string StationHost::waiting_for(core::Tick k) const {
  const auto missing = inbox_.missing_for(k, 0);
  if (lacking_.empty()) return missing;
  return missing.empty() ? lacking_ : missing + "; " + lacking_;
}

void StationHost::resend() {
  sent_.resend(bus_);
  presence_->resend();
}

}  // namespace yard::station
