#pragma once
// When the live pipeline ticks, and at what site time. Two kinds of tick:
//
//   clock    on a fixed grid of wall time, tracking_hz a second; tick k is at site time
//            k / tracking_hz (the pipeline counts them). It drives the simulated world and the
//            cameras read on site time (simulated, replay, frames).
//   arrival  for data from outside (a posted frame, a DDS belief): as soon as it is there, so
//            that its tracks are published without waiting for the clock. Its site time is where
//            its wall-clock instant falls on the clock's grid, so site time stays the wall-clock
//            offset from the start, whatever kind of tick it is.
//
// Rules: no two ticks closer than min_interval of wall time (a flood of posts waits, and what
// waits is taken by one tick); an arrival within min_interval of the next clock tick is taken by
// that clock tick, run early, instead of a tick of its own; a clock more than max_lag behind
// resumes from now instead of racing through the backlog.
//
// No clock of its own: every call is told `now` (tests use made-up times).

#include <chrono>
#include <cstdint>
#include <optional>

namespace intent::server {

struct TickScheduleParams {
  double tracking_hz = 30.0;                         // clock ticks per second of site time
  double speed = 1.0;                                // site seconds per wall second, > 0
  std::chrono::nanoseconds min_interval{5'000'000};  // wall time between two ticks, at least
  std::chrono::nanoseconds max_lag{1'000'000'000};   // behind the clock by more: resume from now
};

class TickSchedule {
 public:
  using Time = std::chrono::steady_clock::time_point;
  enum class Kind { kClock, kArrival };
  struct Next {
    Kind kind;
    Time at;  // when to run it; at <= now means now
  };

  // Site time 0 is at `origin`: clock tick k is due k periods later. Throws
  // std::invalid_argument for a rate, speed or interval that is not positive; a min_interval
  // longer than the clock's period is cut to the period.
  TickSchedule(const TickScheduleParams& params, Time origin);

  // The next tick to run, given that data from outside is waiting (or not).
  Next next(Time now, bool arrival_waiting) const;
  // Site time of an arrival tick run at `now`: the wall-clock offset from the next clock tick's
  // due time, from that tick's stamp, kept strictly between the last tick's stamp and the next
  // clock tick's.
  double arrivalStamp(Time now, double last_stamp_s, double next_clock_stamp_s) const;
  // A tick of that kind ran at `now`.
  void ticked(Kind kind, Time now);

  Time clockDue() const { return clock_due_; }
  // Clock periods abandoned so far by resuming from now after falling behind by over max_lag.
  std::uint64_t droppedPeriods() const { return dropped_periods_; }
  std::chrono::nanoseconds period() const { return period_; }

 private:
  TickScheduleParams params_;
  std::chrono::nanoseconds period_;
  Time clock_due_;
  std::optional<Time> last_tick_;
  std::uint64_t dropped_periods_ = 0;
};

}  // namespace intent::server
