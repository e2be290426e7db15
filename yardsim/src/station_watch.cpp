#include "station_watch.hpp"

#include <algorithm>

namespace yard::sim {

StationWatch::StationWatch(const core::Yard& yard, core::Tick stop_after_ticks)
    : yard_(yard), stop_after_ticks_(stop_after_ticks), stations_(yard.stations().size()) {
  // Before its first status a station is agreed to be what its host starts from: empty.
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    auto& agreed = stations_[i].agreed;
    agreed.station = static_cast<core::StationId>(i);
    agreed.tick = -1;
    agreed.capacity = static_cast<std::uint16_t>(yard.station(agreed.station).capacity);
  }
}

void StationWatch::take(const core::StationStatus& status) {
  if (status.station >= stations_.size()) return;
  received_[status.tick][status.station] = status;
}

StationWatch::Opened StationWatch::open_tick(core::Tick k) {
  Opened opened;
  if (k <= 0) return opened;  // tick 0 opens only once every host has joined; nothing was due
  const auto heard = received_.find(k - 1);
  std::string stopped_names;
  std::string recovered_names;
  auto add = [](std::string& list, const std::string& name) { list += (list.empty() ? "" : ", ") + name; };
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const auto id = static_cast<core::StationId>(i);
    auto& station = stations_[i];
    if (heard != received_.end()) {
      if (auto status = heard->second.find(id); status != heard->second.end()) {
        station.agreed = status->second;
        station.stale_since = -1;
        if (station.stopped) {
          station.stopped = false;
          ++opened.recovered;
          add(recovered_names, yard_.station(id).name);
        }
        continue;
      }
    }
    opened.stale.push_back(id);
    if (station.stale_since < 0) station.stale_since = k;
    if (station.stopped || stop_after_ticks_ <= 0 || k - station.stale_since < stop_after_ticks_) continue;
    station.stopped = true;
    ++opened.stopped;
    add(stopped_names, yard_.station(id).name + " (last status of tick " + std::to_string(station.agreed.tick) + ")");
    // A restarted station host recovers from this: the admissions it had granted stand.
    opened.held.push_back(station.agreed);
    opened.held.back().tick = k - 1;
  }
  if (!stopped_names.empty()) {
    opened.incidents.push_back("tick " + std::to_string(k) + ": no status in time from station(s) " + stopped_names +
                               "; stopped: admitting nobody new until heard from again");
  }
  if (!recovered_names.empty()) {
    opened.incidents.push_back("tick " + std::to_string(k) + ": stopped station(s) " + recovered_names +
                               " heard from again, admitting again");
  }
  received_.erase(received_.begin(), received_.lower_bound(k));
  return opened;
}

bool StationWatch::any_stopped() const {
  return std::any_of(stations_.begin(), stations_.end(), [](const Station& s) { return s.stopped; });
}

}  // namespace yard::sim
