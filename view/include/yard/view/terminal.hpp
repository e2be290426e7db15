#pragma once
/// The yard drawn in a terminal: one character per cell, for machines without a browser.

#include <atomic>
#include <string>
#include <vector>

#include "yard/view/timeline.hpp"

namespace yard::view {

/// One frame as plain text: the map (roads with their arrows, empty bays as their station's
/// symbol, blocked cells blank), a vehicle on the road as the last digit of its id, an
/// occupied bay as '*', a failure's cells as '!', then lines with the tick, the clock, the
/// counts, each station's occupancy and the failure with its cause.
std::vector<std::string> text_frame(const Timeline& timeline, const YardState& state);

/// Draws with ncurses until 'q' or `stop`. Live, it follows the newest tick; replaying, it
/// plays from tick 0 at `speed` ticks a second, with space (pause), + and - (speed), the left
/// and right arrows (a tick), page up and down (an hour of yard time), Home and End. Returns
/// the exit status.
int run_terminal(const Timeline& timeline, bool live, double speed, const std::atomic<bool>& stop);

}  // namespace yard::view
