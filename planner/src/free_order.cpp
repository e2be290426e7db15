#include "free_order.hpp"

#include <algorithm>
#include <cmath>

#include "yard/core/units.hpp"

namespace yard::planner::fluid {
namespace {

using core::StationKind;

constexpr std::array<StationKind, 4> kKinds{StationKind::charging, StationKind::inspection, StationKind::cleaning,
                                            StationKind::loading};
constexpr std::size_t kCharging = 0;
constexpr std::size_t kInspection = 1;
constexpr std::size_t kLoading = 3;

bool has(std::size_t done, std::size_t k) {
  return ((done >> k) & 1U) != 0;
}

std::size_t tasks_done(std::size_t done) {
  return static_cast<std::size_t>(has(done, 0)) + has(done, 1) + has(done, 2);
}

}  // namespace

FreeOrderYard::FreeOrderYard(const core::Yard& yard, const PlanRequest& request, std::size_t steps)
    : metered_(request.policy == core::PolicyKind::orchestrated_metered),
      parking_(yard.capacity_of(StationKind::parking)),
      rate_per_step_(request.demand / request.window_minutes * kStepMinutes),
      window_steps_(static_cast<std::size_t>(std::lround(request.window_minutes / kStepMinutes))),
      failure_rate_(request.inspection_failure_rate),
      exits_(steps + 1, 0.0) {
  // Nearest is judged by ticks: steps are too coarse to tell two close stations apart.
  std::array<std::array<int, 4>, 6> ticks{};
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    ticks[kFromEntrance][k] = drive_ticks(yard, std::nullopt, kKinds[k]);
    ticks[kFromParking][k] = drive_ticks(yard, StationKind::parking, kKinds[k]);
    for (std::size_t from = 0; from < kKinds.size(); ++from)
      ticks[from][k] = drive_ticks(yard, kKinds[from], kKinds[k]);
    for (std::size_t from = 0; from < ticks.size(); ++from) drive_[from][k] = steps_from_ticks(ticks[from][k]);
  }
  for (std::size_t k = 0; k < kKinds.size(); ++k) {
    Kind& kind = kinds_[k];
    kind.capacity = yard.capacity_of(kKinds[k]);
    kind.time = task_time(kKinds[k]);
    kind.arrivals.assign(steps + 1, 0.0);
    kind.ends.assign(steps + 1, {});
    kind.ends_came.assign(steps + 1, {});
    stay_minutes_ += kind.time.mean_minutes + drive_[kFromEntrance][k] * kStepMinutes;
    stay_squared_cv_ += kind.time.squared_cv * kind.time.mean_minutes * kind.time.mean_minutes;
  }
  stay_squared_cv_ /= stay_minutes_ * stay_minutes_;

  steps_out_ = drive_steps(yard, StationKind::loading, std::nullopt);
  for (std::size_t done = 0; done < kClasses; ++done) {
    for (std::size_t from = 0; from < drive_.size(); ++from) {
      auto& next = next_kinds_[done][from];
      for (std::size_t k = 0; k < kLoading; ++k)
        if (!has(done, k)) next.push_back(k);
      if (next.empty()) next.push_back(kLoading);
      std::stable_sort(next.begin(), next.end(),
                       [&](std::size_t a, std::size_t b) { return ticks[from][a] < ticks[from][b]; });
    }
  }
  if (request.policy != core::PolicyKind::isolated) {
    // Eq. 1's overtime term counts from arrival: a cohort joins at the step its vehicles came.
    const double circuit_minutes = core::seconds_from_ticks(yard.expected_circuit_travel_ticks()) / 60.0 + 110.0;
    charging_queue_.emplace(kinds_[kCharging].time.pmf, static_cast<std::size_t>(circuit_minutes / kStepMinutes));
    unparked_needs_.assign(kinds_[kCharging].time.pmf.size(), 0.0);
  }
}

double FreeOrderYard::step(std::size_t n) {
  const double arriving = n < window_steps_ ? rate_per_step_ : 0.0;
  gate_inflow_ += std::min(1.0, kStepMinutes / stay_minutes_) * (arriving / kStepMinutes - gate_inflow_);
  outside_ += arriving;
  outside_came_ += arriving * static_cast<double>(n);
  for (auto& kind : kinds_) {
    kind.incoming -= kind.arrivals[n];
    kind.working += kind.arrivals[n];
  }
  finish_tasks(n);
  share_bays(n);
  move_parked(n);
  move_free(n);
  admit(n);
  for (auto& kind : kinds_) {
    const double alpha = std::min(1.0, kStepMinutes / std::max(kind.time.mean_minutes, kStepMinutes));
    kind.inflow_per_minute += alpha * (kind.sent_now / kStepMinutes - kind.inflow_per_minute);
    kind.sent_now = 0.0;
  }
  exited_ += exits_[n];
  return exits_[n];
}

/// Vehicles that come to a kind at random wait for a bay before every bay is taken: of its
/// bays, the share busy_share gives for the vehicles there and waiting for it, unless it is
/// offered more than it serves. After the window the queue is a backlog that takes every
/// bay that frees.
void FreeOrderYard::share_bays(std::size_t n) {
  // Those who want a bay now: parked, done this step, or outside.
  std::array<double, 4> waiting{};
  for (std::size_t done = 0; done < kClasses; ++done) {
    double wanting = parked_[done] + (done == 0 ? outside_ : 0.0);
    for (double v : free_[done]) wanting += v;
    for (std::size_t k : next_kinds(done, kFromParking)) waiting[k] += wanting;
  }
  // Vehicles reach the kinds as Poisson arrivals pass through the yard, except behind the
  // metered gate, which lets one in as another finishes: its departures are smoother, by
  // Whitt's linking equation for a GI/G/m station (m the parking bays, at the gate's load).
  double arrival_cv2 = 1.0;
  if (metered_) {
    const double rho = std::min(1.0, with_tasks_left(n) / std::max(1.0, parking_));
    arrival_cv2 = 1.0 + rho * rho * (stay_squared_cv_ - 1.0) / std::sqrt(std::max(1.0, parking_));
  }
  for (std::size_t k = 0; k < kinds_.size(); ++k) {
    Kind& kind = kinds_[k];
    double share = 1.0;
    if (n < window_steps_) {
      const double in_system = kind.working + kind.incoming + waiting[k];
      const double offered = kind.inflow_per_minute * kind.time.mean_minutes / kind.capacity;
      share = std::max(busy_share(kind.capacity, in_system, arrival_cv2, kind.time.squared_cv), std::min(1.0, offered));
    }
    kind.usable = kind.capacity * share;
  }
}

double FreeOrderYard::waiting_inside() const {
  double waiting = 0.0;
  for (double p : parked_) waiting += p;
  return waiting;
}

void FreeOrderYard::add_occupancy(std::array<double, core::kStationKindCount>& busy,
                                  std::array<double, core::kStationKindCount>& waiting) const {
  for (std::size_t k = 0; k < kinds_.size(); ++k) busy[static_cast<std::size_t>(kKinds[k])] += kinds_[k].working;
  for (std::size_t done = 0; done < kClasses; ++done) {
    for (std::size_t k : next_kinds(done, kFromParking)) waiting[static_cast<std::size_t>(kKinds[k])] += parked_[done];
  }
}

void FreeOrderYard::finish_tasks(std::size_t n) {
  for (auto& by_place : free_) by_place.fill(0.0);
  for (auto& by_place : free_came_) by_place.fill(0.0);
  for (std::size_t k = 0; k < kinds_.size(); ++k) {
    Kind& kind = kinds_[k];
    for (std::size_t done = 0; done < kClasses; ++done) {
      double ended = kind.ends[n][done];
      if (ended <= 0.0) continue;
      const double came = kind.ends_came[n][done] / ended;
      kind.working -= ended;
      if (k == kLoading) {
        exits_[std::min(n + static_cast<std::size_t>(steps_out_), exits_.size() - 1)] += ended;
        continue;
      }
      if (k == kInspection) {
        // Failed vehicles stay in parking for good; the fluid counts them out of the circuit.
        failed_ += ended * failure_rate_;
        ended -= ended * failure_rate_;
      }
      free_[done][k] += ended;
      free_came_[done][k] += ended * came;
    }
  }
}

/// Vehicles in parking take a bay before anyone else: in the yard the longest, they top
/// Eq. 1's overtime term; those with more tasks done first.
void FreeOrderYard::move_parked(std::size_t n) {
  for (std::size_t count = 4; count-- > 0;) {
    for (std::size_t done = 0; done < kClasses; ++done) {
      if (tasks_done(done) != count || parked_[done] <= kNegligible) continue;
      const double came = parked_came_[done] / parked_[done];
      const double sent = send(n, done, kFromParking, parked_[done], came);
      parked_[done] -= sent;
      parked_came_[done] -= sent * came;
    }
  }
}

/// A vehicle done with a task leaves its bay at once: for the nearest kind it still needs
/// with room, or for parking.
void FreeOrderYard::move_free(std::size_t n) {
  for (std::size_t done = 0; done < kClasses; ++done) {
    for (std::size_t from = 0; from < kLoading; ++from) {
      const double vehicles = free_[done][from];
      if (vehicles <= kNegligible) continue;
      const double came = free_came_[done][from] / vehicles;
      const double left = vehicles - send(n, done, from, vehicles, came);
      if (left <= kNegligible) continue;
      park(done, left, came);
    }
  }
}

/// Everyone enters at once, except under the metered gate: there the head of the queue
/// enters while a task bay has room for it and parking a bay for every vehicle inside with
/// tasks left.
void FreeOrderYard::admit(std::size_t n) {
  double admitted = outside_;
  if (metered_) {
    double room = 0.0;
    for (std::size_t k = 0; k < kLoading; ++k) room += kinds_[k].room();
    // The gate is a queue whose servers are the parking bays and whose service is the stay
    // of a vehicle with tasks left: arrivals at random queue at it before every bay is
    // taken (busy_share), unless the yard is offered more than it serves. After the window
    // the queue outside is a backlog that enters as room frees.
    const int bays = static_cast<int>(parking_);
    const double inside = with_tasks_left(n);
    double share = 1.0;
    if (n < window_steps_) {
      share = std::max(busy_share(bays, inside + outside_, 1.0, stay_squared_cv_),
                       std::min(1.0, gate_inflow_ * stay_minutes_ / bays));
    }
    admitted = std::clamp(std::min(bays * share - inside, room), 0.0, outside_);
  }
  const double came = outside_ > 0.0 ? outside_came_ / outside_ : static_cast<double>(n);
  outside_ -= admitted;
  outside_came_ -= admitted * came;
  admitted_ += admitted;
  if (charging_queue_ && admitted > 0.0) {
    const auto& pmf = kinds_[kCharging].time.pmf;
    for (std::size_t j = 0; j < pmf.size(); ++j) unparked_needs_[j] += admitted * pmf[j];
    unparked_ += admitted;
  }
  const double left = admitted - send(n, 0, kFromEntrance, admitted, came);
  if (left > kNegligible) park(0, left, came);
}

void FreeOrderYard::park(std::size_t done, double vehicles, double came) {
  parked_[done] += vehicles;
  parked_came_[done] += vehicles * came;
  if (!charging_queue_ || has(done, kCharging)) return;
  charging_queue_->join_with(static_cast<std::size_t>(std::max(0.0, std::round(came))), take_unparked(vehicles));
}

const std::vector<double>& FreeOrderYard::take_unparked(double vehicles) {
  moved_.assign(unparked_needs_.size(), 0.0);
  if (unparked_ <= kNegligible || vehicles <= 0.0) return moved_;
  const double share = std::min(1.0, vehicles / unparked_);
  for (std::size_t j = 0; j < unparked_needs_.size(); ++j) {
    moved_[j] = unparked_needs_[j] * share;
    unparked_needs_[j] -= moved_[j];
  }
  unparked_ -= unparked_ * share;
  return moved_;
}

double FreeOrderYard::send(std::size_t n, std::size_t done, std::size_t from, double vehicles, double came) {
  double sent = 0.0;
  for (std::size_t k : next_kinds(done, from)) {
    const double moving = std::min(vehicles - sent, kinds_[k].room());
    if (moving <= kNegligible) continue;
    start_drive(n, k, done, from, moving, came);
    sent += moving;
  }
  return sent;
}

void FreeOrderYard::start_drive(std::size_t n, std::size_t k, std::size_t done, std::size_t from, double vehicles,
                                double came) {
  Kind& kind = kinds_[k];
  kind.incoming += vehicles;
  kind.sent_now += vehicles;
  const std::size_t last = kind.arrivals.size() - 1;
  const std::size_t reach = std::min(n + static_cast<std::size_t>(drive_[from][k]), last);
  kind.arrivals[reach] += vehicles;
  const std::size_t after = done | (std::size_t{1} << k);
  const std::size_t to = k == kLoading ? done : after;
  // A parked vehicle that needed charging leaves the charging queue: in Eq. 1's order when
  // it takes a charging bay, at random when it takes another kind.
  const bool queued_for_charging = from == kFromParking && charging_queue_ && !has(done, kCharging);
  if (queued_for_charging && k != kCharging) {
    const auto& left = charging_queue_->leave(vehicles);
    for (std::size_t j = 0; j < left.size(); ++j) unparked_needs_[j] += left[j];
    unparked_ += vehicles;
  }
  if (k == kCharging && charging_queue_) {
    const auto& by_need = queued_for_charging ? charging_queue_->take(n, vehicles) : take_unparked(vehicles);
    for (std::size_t j = 0; j < by_need.size(); ++j) end_at(kind, std::min(reach + 1 + j, last), to, by_need[j], came);
    return;
  }
  for (std::size_t j = 0; j < kind.time.pmf.size(); ++j) {
    end_at(kind, std::min(reach + 1 + j, last), to, vehicles * kind.time.pmf[j], came);
  }
}

void FreeOrderYard::end_at(Kind& kind, std::size_t at, std::size_t done, double vehicles, double came) {
  kind.ends[at][done] += vehicles;
  kind.ends_came[at][done] += vehicles * came;
}

double FreeOrderYard::with_tasks_left(std::size_t n) const {
  double leaving = 0.0;
  const auto out = static_cast<std::size_t>(steps_out_);
  for (std::size_t k = n + 1; k <= n + out && k < exits_.size(); ++k) leaving += exits_[k];
  return in_yard() - leaving;
}

}  // namespace yard::planner::fluid
