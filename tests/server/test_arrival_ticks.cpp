// Arrival ticks in-process: data from outside is tracked and published between clock ticks,
// while everything on the clock (the world, simulated cameras, inference's cadence, the clock's
// stamps) goes on as if it had not come.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pipeline/pipeline.h"
#include "site/site_config.h"

namespace intent::server {
namespace {

// The demo lab with an external camera, as a detector posting to intentd has.
SiteConfig demoWithDetector() {
  nlohmann::json doc = demoSiteDocument();
  doc["cameras"].push_back({{"id", "door"}, {"source", "external"}});
  return parseSite(doc);
}
constexpr std::size_t kDoor = 2;

PostedDetections atTheDoor(double stamp_s) {
  PostedDetections d;
  d.camera = kDoor;
  d.stamp_s = stamp_s;
  d.points_m = {{6.0, 4.0}};
  return d;
}

TEST(ArrivalTicks, TakeOnlyWhatArrivedAndPublishTheNewTracksAtOnce) {
  Pipeline p(demoWithDetector());
  SnapshotPtr inferred;
  for (int i = 0; i < 31; ++i)  // clock tick 30 runs inference, 31 does not
    if (auto s = p.tick()) inferred = s;
  ASSERT_TRUE(inferred);
  ASSERT_DOUBLE_EQ(inferred->inference_stamp_s, 1.0);
  const std::vector<RobotInput> robots = p.lastInputs().robots;  // as the last clock tick left them
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_FALSE(p.arrivalWaiting());

  ASSERT_TRUE(p.post(atTheDoor(42.0)));
  EXPECT_TRUE(p.arrivalWaiting());
  const double stamp = p.time() + 0.01;
  const SnapshotPtr s = p.tickOnArrival(stamp);
  ASSERT_TRUE(s) << "an arrival tick publishes";
  EXPECT_FALSE(p.arrivalWaiting());
  EXPECT_EQ(s->stamp_s, stamp);
  EXPECT_EQ(s->inference_stamp_s, 1.0) << "the posteriors are the last inference's";
  EXPECT_EQ(s->tick, inferred->tick + 1);
  EXPECT_EQ(p.clockTicks(), 31u);
  EXPECT_EQ(p.ticks(), 32u);

  const TickInputs& in = p.lastInputs();
  EXPECT_FALSE(in.on_clock);
  EXPECT_TRUE(in.arrived);
  EXPECT_EQ(in.stamp_s, stamp);
  EXPECT_FALSE(in.cameras[0].has_frame) << "simulated cameras see on the clock only";
  EXPECT_FALSE(in.cameras[1].has_frame);
  ASSERT_TRUE(in.cameras[kDoor].has_frame);
  EXPECT_EQ(in.cameras[kDoor].detections.size(), 1u);
  EXPECT_TRUE(in.robots.empty()) << "nobody moved the robots";

  // The agents are the last inference's (those whose tracks fusion still reports), the robot
  // where the last clock tick put it.
  std::size_t robots_seen = 0;
  for (const auto& a : s->agents) {
    bool known = false;
    for (const auto& b : inferred->agents) known = known || b.id == a.id;
    EXPECT_TRUE(known) << a.id;
    if (!a.robot) continue;
    ++robots_seen;
    EXPECT_EQ(a.position.x, robots[0].position.x);
    EXPECT_EQ(a.position.y, robots[0].position.y);
  }
  EXPECT_EQ(robots_seen, 1u);
  EXPECT_GE(s->agents.size(), 3u);
  // The posterior history is of inference updates: republishing them adds nothing.
  for (const auto& [id, h] : s->history) {
    ASSERT_TRUE(inferred->history.count(id));
    EXPECT_EQ(h.size(), inferred->history.at(id).size()) << id;
  }
  EXPECT_EQ(s->cameras[kDoor].last_stamp_s, 42.0);
  EXPECT_TRUE(s->cameras[kDoor].live);

  // The clock goes on on its grid: tick 32 at exactly 32 / 30 s.
  EXPECT_EQ(p.nextClockStamp(), 32.0 / 30.0);
  EXPECT_FALSE(p.tick()) << "a clock tick with nothing arrived publishes on the inference cadence only";
  EXPECT_EQ(p.time(), 32.0 / 30.0);
}

TEST(ArrivalTicks, RefuseAStampOutsideTheirClockPeriod) {
  Pipeline p(demoWithDetector());
  for (int i = 0; i < 5; ++i) p.tick();
  EXPECT_THROW(p.tickOnArrival(p.time()), std::invalid_argument);
  EXPECT_THROW(p.tickOnArrival(p.nextClockStamp()), std::invalid_argument);
  EXPECT_THROW(p.tickOnArrival(std::nan("")), std::invalid_argument);
  EXPECT_EQ(p.ticks(), 5u);  // nothing ran
  EXPECT_TRUE(p.tickOnArrival(0.5 * (p.time() + p.nextClockStamp())) == nullptr)
      << "nothing arrived: nothing to publish";
}

TEST(ArrivalTicks, AClockTickThatTookArrivedDataPublishesOffTheInferenceCadence) {
  Pipeline p(demoWithDetector());
  for (int i = 0; i < 31; ++i) p.tick();
  ASSERT_TRUE(p.post(atTheDoor(7.0)));
  const SnapshotPtr s = p.tick();  // clock tick 32: no inference
  ASSERT_TRUE(s);
  EXPECT_TRUE(p.lastInputs().on_clock);
  EXPECT_TRUE(p.lastInputs().arrived);
  EXPECT_TRUE(p.lastInputs().cameras[0].has_frame);
  EXPECT_LT(s->inference_stamp_s, s->stamp_s);
  EXPECT_EQ(s->cameras[kDoor].last_stamp_s, 7.0);
}

}  // namespace
}  // namespace intent::server
