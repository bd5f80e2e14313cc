#include "runner/tick_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intent::server {

TickSchedule::TickSchedule(const TickScheduleParams& params, Time origin) : params_(params) {
  if (!(params_.tracking_hz > 0.0) || !(params_.speed > 0.0) || params_.min_interval.count() <= 0 ||
      params_.max_lag.count() < 0)
    throw std::invalid_argument("TickScheduleParams: tracking_hz, speed and min_interval must be > 0, max_lag >= 0");
  period_ = std::chrono::nanoseconds(std::llround(1e9 / params_.tracking_hz / params_.speed));
  params_.min_interval = std::min(params_.min_interval, period_);
  clock_due_ = origin + period_;
}

TickSchedule::Next TickSchedule::next(Time now, bool arrival_waiting) const {
  const Time earliest = last_tick_ ? *last_tick_ + params_.min_interval : Time::min();
  if (!arrival_waiting) return {Kind::kClock, std::max(clock_due_, earliest)};
  const Time at = std::max(now, earliest);
  // The clock tick is (nearly) due anyway: it takes the data, a little early, rather than two
  // ticks running within min_interval of each other.
  if (clock_due_ - at <= params_.min_interval) return {Kind::kClock, at};
  return {Kind::kArrival, at};
}

double TickSchedule::arrivalStamp(Time now, double last_stamp_s, double next_clock_stamp_s) const {
  const double ahead_s = std::chrono::duration<double>(clock_due_ - now).count() * params_.speed;
  // A microsecond of site time either side keeps stamps strictly increasing when the wall clock
  // and the grid disagree by a hair (a clock tick run early, rounding).
  constexpr double kMargin_s = 1e-6;
  const double lo = last_stamp_s + kMargin_s, hi = next_clock_stamp_s - kMargin_s;
  if (!(lo < hi)) return 0.5 * (last_stamp_s + next_clock_stamp_s);
  return std::clamp(next_clock_stamp_s - ahead_s, lo, hi);
}

void TickSchedule::ticked(Kind kind, Time now) {
  last_tick_ = now;
  if (kind != Kind::kClock) return;
  clock_due_ += period_;
  // Far behind (a stalled machine, a debugger): do not race through the backlog, resume the
  // rate from now. Site time still advances one period per clock tick.
  if (now - clock_due_ > params_.max_lag) {
    dropped_periods_ += static_cast<std::uint64_t>((now - clock_due_) / period_);
    clock_due_ = now;
  }
}

}  // namespace intent::server
