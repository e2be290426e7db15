#pragma once
/// The JSON yard-view answers with (docs/view.md, "HTTP API"), in the trace's vocabulary of
/// cells, statuses and station names.

#include <nlohmann/json.hpp>

#include "yard/view/timeline.hpp"

namespace yard::view {

/// GET /api/run: the run's parameters, whether it is live or a replay, the newest tick and,
/// once it is over, its end tick and outcome.
nlohmann::ordered_json run_json(const Timeline& timeline, bool live);

/// GET /api/state: {"t", "clock", "vehicles": [{"v", "cell", "status", "station"[, "path"]}],
/// "stations": [{"name", "kind", "capacity", "occupants"}], "arrivals", "exited",
/// "throughput_per_hour", "failure"}.
nlohmann::ordered_json state_json(const Timeline& timeline, const YardState& state);

/// "hh:mm:ss" of yard time at tick t.
std::string clock_text(core::Tick t);

}  // namespace yard::view
