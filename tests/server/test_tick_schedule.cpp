// The live pipeline's tick rules (server/runner/tick_schedule.h), on made-up wall-clock times.
#include "runner/tick_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace intent::server {
namespace {

using namespace std::chrono_literals;
using Kind = TickSchedule::Kind;
using Time = TickSchedule::Time;

const Time kOrigin = Time{} + 100s;

TickScheduleParams thirtyHz() {
  TickScheduleParams p;
  p.tracking_hz = 30.0;
  p.min_interval = 5ms;
  return p;
}

TEST(TickSchedule, TheClockTicksEveryPeriodFromTheOrigin) {
  TickSchedule s(thirtyHz(), kOrigin);
  EXPECT_EQ(s.period(), 33'333'333ns);
  auto next = s.next(kOrigin, false);
  EXPECT_EQ(next.kind, Kind::kClock);
  EXPECT_EQ(next.at, kOrigin + s.period());
  s.ticked(Kind::kClock, next.at + 2ms);  // the timer fired late: the grid does not move
  EXPECT_EQ(s.next(next.at + 2ms, false).at, kOrigin + 2 * s.period());
}

TEST(TickSchedule, DataThatArrivesIsTickedAtOnceWithTheSiteTimeOfItsInstant) {
  TickSchedule s(thirtyHz(), kOrigin);
  s.ticked(Kind::kClock, kOrigin + s.period());  // clock tick 1, site time 1/30
  const Time now = kOrigin + s.period() + 12ms;
  const auto next = s.next(now, true);
  EXPECT_EQ(next.kind, Kind::kArrival);
  EXPECT_EQ(next.at, now);
  // 12 ms after tick 1 on the wall clock is 12 ms after it in site time.
  EXPECT_NEAR(s.arrivalStamp(now, 1.0 / 30.0, 2.0 / 30.0), 1.0 / 30.0 + 0.012, 1e-9);
}

TEST(TickSchedule, NoTwoTicksCloserThanTheMinimumInterval) {
  TickSchedule s(thirtyHz(), kOrigin);
  s.ticked(Kind::kClock, kOrigin + s.period());
  const Time t = kOrigin + s.period() + 10ms;
  s.ticked(Kind::kArrival, t);
  // More data 1 ms later waits until 5 ms after the last tick, then one tick takes it all.
  const auto next = s.next(t + 1ms, true);
  EXPECT_EQ(next.kind, Kind::kArrival);
  EXPECT_EQ(next.at, t + 5ms);
  // Nor does the clock run sooner than that after an arrival tick.
  const Time just_before_clock = kOrigin + 2 * s.period() - 1ms;
  s.ticked(Kind::kArrival, just_before_clock);
  EXPECT_EQ(s.next(just_before_clock, false).at, just_before_clock + 5ms);
}

TEST(TickSchedule, DataArrivingJustBeforeTheClockTickIsTakenByItEarly) {
  TickSchedule s(thirtyHz(), kOrigin);
  const Time due = kOrigin + s.period();
  const auto next = s.next(due - 3ms, true);  // within min_interval of the clock tick
  EXPECT_EQ(next.kind, Kind::kClock);
  EXPECT_EQ(next.at, due - 3ms);
  s.ticked(Kind::kClock, due - 3ms);
  EXPECT_EQ(s.clockDue(), due + s.period());  // the grid goes on from where it was
}

TEST(TickSchedule, ArrivalStampsStayBetweenTheTicksAroundThem) {
  TickSchedule s(thirtyHz(), kOrigin);
  const Time due = kOrigin + s.period();
  // A wall clock that says the arrival is before the last tick's site time (a clock tick run
  // early) or past the next one (a stall) still gives a stamp strictly between them.
  EXPECT_GT(s.arrivalStamp(kOrigin, 0.02, 1.0 / 30.0), 0.02);
  EXPECT_LT(s.arrivalStamp(due + 50ms, 0.0, 1.0 / 30.0), 1.0 / 30.0);
}

TEST(TickSchedule, FarBehindTheClockResumesFromNow) {
  TickSchedule s(thirtyHz(), kOrigin);
  const Time late = kOrigin + 3s;  // a stall of three seconds
  s.ticked(Kind::kClock, late);
  EXPECT_EQ(s.clockDue(), late);
  s.ticked(Kind::kClock, late);
  EXPECT_EQ(s.clockDue(), late + s.period());
}

TEST(TickSchedule, RefusesWhatCannotSchedule) {
  TickScheduleParams p = thirtyHz();
  p.min_interval = 0ns;
  EXPECT_THROW(TickSchedule(p, kOrigin), std::invalid_argument);
  p = thirtyHz();
  p.tracking_hz = 0.0;
  EXPECT_THROW(TickSchedule(p, kOrigin), std::invalid_argument);
  p = thirtyHz();
  p.min_interval = 1s;  // longer than the period: cut to it
  TickSchedule s(p, kOrigin);
  s.ticked(Kind::kClock, kOrigin + s.period());
  EXPECT_EQ(s.next(kOrigin + s.period(), false).at, kOrigin + 2 * s.period());
}

}  // namespace
}  // namespace intent::server
