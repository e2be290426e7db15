#include "yard/view/terminal.hpp"

#include <curses.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "yard/view/api.hpp"

namespace yard::view {
namespace {

using Clock = std::chrono::steady_clock;

/// The character of an empty cell: roads keep their arrows, bays their station's symbol.
char ground(const core::Yard& yard, core::Cell c) {
  const char m = yard.map()[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)];
  return m == '#' ? ' ' : m;
}

std::string number(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

/// Station occupancies, "charging-a 5/7", wrapped at `width` columns.
std::vector<std::string> station_lines(const Timeline& timeline, const YardState& state, std::size_t width) {
  std::vector<std::string> lines(1);
  for (const auto& s : state.stations) {
    const auto& station = timeline.yard().station(s.station);
    const std::string item =
        station.name + " " + std::to_string(s.occupants.size()) + "/" + std::to_string(station.capacity);
    if (!lines.back().empty() && lines.back().size() + 2 + item.size() > width) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : "  ") + item;
  }
  return lines;
}

std::vector<std::string> status_lines(const Timeline& timeline, const YardState& state) {
  std::size_t in_yard = 0;
  for (const auto& v : state.vehicles) {
    const auto s = v.now.status;
    if (s != core::VehicleStatus::exited && s != core::VehicleStatus::waiting_outside) ++in_yard;
  }
  std::vector<std::string> lines;
  lines.push_back("tick " + std::to_string(state.t) + "  " + clock_text(state.t) + "  arrivals " +
                  std::to_string(state.arrivals) + "  exited " + std::to_string(state.exited) + "  throughput " +
                  number(state.throughput_per_hour, 2) + "/h  in yard " + std::to_string(in_yard));
  const auto width = std::max<std::size_t>(60, static_cast<std::size_t>(timeline.yard().width()));
  for (auto& line : station_lines(timeline, state, width)) lines.push_back(std::move(line));
  if (state.failure) {
    lines.push_back("FAILED at tick " + std::to_string(*state.failure->failure) + " (" +
                    clock_text(*state.failure->failure) + "): " + state.failure->result + ": " + state.failure->cause);
  }
  return lines;
}

}  // namespace

std::vector<std::string> text_frame(const Timeline& timeline, const YardState& state) {
  const auto& yard = timeline.yard();
  std::vector<std::string> rows(static_cast<std::size_t>(yard.height()),
                                std::string(static_cast<std::size_t>(yard.width()), ' '));
  for (int y = 0; y < yard.height(); ++y) {
    for (int x = 0; x < yard.width(); ++x) {
      rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] =
          ground(yard, core::Cell{static_cast<std::int16_t>(x), static_cast<std::int16_t>(y)});
    }
  }
  auto put = [&rows](core::Cell c, char ch) {
    rows[static_cast<std::size_t>(c.y)][static_cast<std::size_t>(c.x)] = ch;
  };
  for (const auto& v : state.vehicles) {
    if (!v.now.cell.on_grid()) continue;
    const bool in_bay = yard.kind(v.now.cell) == core::CellKind::bay;
    put(v.now.cell, in_bay ? '*' : static_cast<char>('0' + v.vehicle % 10));
  }
  for (core::Cell c : state.failure_cells) put(c, '!');
  for (auto& line : status_lines(timeline, state)) rows.push_back(std::move(line));
  return rows;
}

namespace {

enum Pair : short { kDriving = 1, kGate, kInside, kParked, kFailedInspection, kStranded, kFailure, kRoad };

short pair_of(core::VehicleStatus s) {
  switch (s) {
    case core::VehicleStatus::driving:
      return kDriving;
    case core::VehicleStatus::at_gate:
      return kGate;
    case core::VehicleStatus::in_station:
      return kInside;
    case core::VehicleStatus::parked:
      return kParked;
    case core::VehicleStatus::failed_inspection:
      return kFailedInspection;
    case core::VehicleStatus::stranded:
      return kStranded;
    default:
      return 0;
  }
}

void start_colors() {
  if (!has_colors()) return;
  start_color();
  use_default_colors();
  init_pair(kDriving, COLOR_GREEN, -1);
  init_pair(kGate, COLOR_YELLOW, -1);
  init_pair(kInside, COLOR_CYAN, -1);
  init_pair(kParked, COLOR_BLUE, -1);
  init_pair(kFailedInspection, COLOR_MAGENTA, -1);
  init_pair(kStranded, COLOR_RED, -1);
  init_pair(kFailure, COLOR_WHITE, COLOR_RED);
  init_pair(kRoad, COLOR_WHITE, -1);
}

void draw(const Timeline& timeline, const YardState& state, const std::string& footer) {
  erase();
  const auto rows = text_frame(timeline, state);
  for (std::size_t y = 0; y < rows.size(); ++y) mvaddnstr(static_cast<int>(y), 0, rows[y].c_str(), COLS);
  // Colour every vehicle by its status over the plain frame.
  for (const auto& v : state.vehicles) {
    if (!v.now.cell.on_grid()) continue;
    mvchgat(v.now.cell.y, v.now.cell.x, 1, A_BOLD, pair_of(v.now.status), nullptr);
  }
  for (core::Cell c : state.failure_cells) mvchgat(c.y, c.x, 1, A_BOLD, kFailure, nullptr);
  mvaddnstr(static_cast<int>(rows.size()) + 1, 0, footer.c_str(), COLS);
  refresh();
}

/// Replay position and speed, moved by the keys.
struct Player {
  double t = 0.0;
  double speed = 60.0;
  bool paused = false;

  /// False for 'q'.
  bool key(int ch, core::Tick end) {
    const double step = ch == KEY_NPAGE || ch == KEY_PPAGE ? 60.0 * 60.0 / core::kTickSeconds : 1.0;
    switch (ch) {
      case 'q':
        return false;
      case ' ':
        paused = !paused;
        break;
      case '+':
        speed = std::min(speed * 2.0, 100'000.0);
        break;
      case '-':
        speed = std::max(speed / 2.0, 1.0);
        break;
      case KEY_RIGHT:
      case KEY_NPAGE:
        t = std::min(t + step, static_cast<double>(end));
        break;
      case KEY_LEFT:
      case KEY_PPAGE:
        t = std::max(t - step, 0.0);
        break;
      case KEY_HOME:
        t = 0.0;
        break;
      case KEY_END:
        t = static_cast<double>(end);
        break;
      default:
        break;
    }
    return true;
  }
};

}  // namespace

int run_terminal(const Timeline& timeline, bool live, double speed, const std::atomic<bool>& stop) {
  initscr();
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  curs_set(0);
  timeout(50);
  start_colors();
  Player player;
  player.speed = speed;
  auto last = Clock::now();
  while (!stop) {
    const core::Tick newest = timeline.newest();
    const int ch = getch();
    if (ch != ERR && !player.key(ch, std::max<core::Tick>(newest, 0))) break;
    const auto now = Clock::now();
    if (!player.paused && !live) {
      player.t = std::min(player.t + player.speed * std::chrono::duration<double>(now - last).count(),
                          static_cast<double>(std::max<core::Tick>(newest, 0)));
    }
    last = now;
    if (newest < 0) {
      erase();
      mvaddstr(0, 0, "waiting for the run's first tick ... (q quits)");
      refresh();
      continue;
    }
    const core::Tick t = live ? newest : static_cast<core::Tick>(player.t);
    const std::string footer = live ? "live: q quits"
                                    : std::string(player.paused ? "paused" : "playing") + " at " +
                                          number(player.speed, 0) +
                                          " ticks/s: space pause, + - speed, arrows a tick, page up/down an hour, "
                                          "Home End, q quits";
    draw(timeline, timeline.state_at(std::max(t, timeline.first())), footer);
  }
  endwin();
  return 0;
}

}  // namespace yard::view
