// The site's robot fleet (server/robots/robot_fleet.h): velocity measured from poses, freshness
// in site time, limits from the site file reaching the planner, a stale or stopped robot
// commanded zero, a standby planning nothing for the DDS robots; and in the pipeline, a DDS
// robot's agent moving at the velocity its poses say.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "pipeline/pipeline.h"
#include "robots/pose_velocity.h"
#include "robots/robot_fleet.h"
#include "site/site_config.h"

namespace {

using namespace intent;
using namespace intent::server;

// Two DDS robots on a 10 x 10 m floor, camera_stale_after_s 1 s; b's radius as given.
SiteConfig twoRobots(double b_radius_m = 0.3) {
  const nlohmann::json doc = {
      {"name", "fleet"},
      {"floor", {{"min", {0, 0}}, {"max", {10, 10}}}},
      {"goals", {{{"id", 1}, {"name", "a"}, {"position", {1, 1}}}, {{"id", 2}, {"name", "b"}, {"position", {9, 9}}}}},
      {"cameras", {{{"id", "remote"}, {"source", "dds"}}}},
      {"robots",
       {{{"id", "a"}, {"source", "dds"}, {"radius_m", 0.3}, {"speed_mps", 0.5}},
        {{"id", "b"}, {"source", "dds"}, {"radius_m", b_radius_m}, {"speed_mps", 0.5}}}},
      {"rates", {{"tracking_hz", 10}, {"inference_hz", 10}}},
      {"params", {{"camera_stale_after_s", 1.0}}}};
  return parseSite(doc);
}

FleetTick at(double stamp_s) {
  FleetTick t;
  t.stamp_s = stamp_s;
  t.dt_s = 0.1;
  return t;
}

const RobotCommand& commandOf(const std::vector<RobotCommand>& commands, const std::string& id) {
  for (const auto& c : commands)
    if (c.robot == id) return c;
  throw std::runtime_error("no command for " + id);
}

TEST(PoseVelocity, AKnownMotionIsMeasuredFromItsPoses) {
  PoseVelocity v;
  const Vec2 velocity{0.4, -0.25}, start{2.0, 3.0};
  EXPECT_EQ(v.velocity().x, 0.0) << "no velocity from one pose";
  for (int i = 0; i <= 10; ++i) {
    const double t = 100.0 + 0.1 * i;  // the robot's own clock: only differences count
    ASSERT_TRUE(v.add(t, start + velocity * (0.1 * i)));
  }
  EXPECT_NEAR(v.velocity().x, velocity.x, 1e-9);
  EXPECT_NEAR(v.velocity().y, velocity.y, 1e-9);
  EXPECT_FALSE(v.add(100.5, {0.0, 0.0})) << "an older pose must not move the robot back";
  EXPECT_EQ(v.position()->x, start.x + velocity.x * 1.0);
  // A second sample 5 ms later is not differenced against the first (noise / 5 ms is no speed).
  ASSERT_TRUE(v.add(101.005, start + velocity * 1.0 + Vec2{0.01, 0.0}));
  EXPECT_NEAR(v.velocity().x, (velocity.x * 0.1 + 0.01) / 0.105, 1e-9) << "differenced against 0.105 s back";
  // After a silence longer than max_span_s, one pose says nothing about the velocity.
  ASSERT_TRUE(v.add(102.0, {5.0, 5.0}));
  EXPECT_EQ(v.velocity().x, 0.0);
  EXPECT_EQ(v.velocity().y, 0.0);
  EXPECT_THROW(PoseVelocity(PoseVelocityParams{0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(PoseVelocity(PoseVelocityParams{0.2, 0.1}), std::invalid_argument);
}

TEST(RobotFleet, VelocityComesFromThePosesOwnStampsNotTheirArrival) {
  RobotFleet fleet(twoRobots());
  // Three poses 0.1 s apart on the robot's clock, all taken in by the pipeline at one tick.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(fleet.observePose("a", {1.0 + 0.03 * i, 2.0}, 4.0, 50.0 + 0.1 * i));
  EXPECT_NEAR(fleet.velocity("a").x, 0.3, 1e-9);
  EXPECT_NEAR(fleet.velocity("a").y, 0.0, 1e-9);
  // Without stamps of their own, arrival (site) times measure it.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(fleet.observePose("b", {5.0, 1.0 + 0.05 * i}, 4.0 + 0.1 * i));
  EXPECT_NEAR(fleet.velocity("b").y, 0.5, 1e-9);
  EXPECT_THROW(fleet.observePose("nobody", {}, 4.0), std::invalid_argument);
  // The status says the measured velocity, the command apart.
  fleet.setPlan("a", planning::GoalPlan::single({8.0, 2.0}));
  fleet.commandAll(at(4.1));
  const auto statuses = fleet.statuses("dds");
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_NEAR(statuses[0].velocity.x, 0.3, 1e-9);
  EXPECT_GT(statuses[0].command.x, 0.0);
  // Age in site time: the latest the fleet has seen is b's last pose, taken at 4.2.
  EXPECT_NEAR(*statuses[0].pose_age_s, 0.2, 1e-9);
}

TEST(RobotFleet, AStaleRobotIsCommandedZeroAndSeenByNobody) {
  RobotFleet fleet(twoRobots());
  ASSERT_TRUE(fleet.observePose("a", {2.0, 2.0}, 0.0));
  ASSERT_TRUE(fleet.observePose("b", {2.0, 4.0}, 0.0));
  ASSERT_TRUE(fleet.setPlan("a", planning::GoalPlan::single({8.0, 2.0})));
  auto commands = fleet.commandAll(at(1.0));  // 1 s of site time: still fresh (the limit is inclusive)
  EXPECT_GT(norm(commandOf(commands, "a").velocity), 0.05);
  EXPECT_EQ(norm(commandOf(commands, "b").velocity), 0.0) << "b has a stop plan";
  EXPECT_EQ(fleet.freshRobots(1.0).size(), 2u);
  commands = fleet.commandAll(at(1.2));
  EXPECT_EQ(norm(commandOf(commands, "a").velocity), 0.0) << "a stale pose gets zero";
  EXPECT_EQ(commandOf(commands, "a").plan, "single") << "and keeps its plan";
  EXPECT_TRUE(fleet.freshRobots(1.2).empty());
  EXPECT_FALSE(fleet.statuses("dds")[0].connected);
  // A new pose: planned again.
  ASSERT_TRUE(fleet.observePose("a", {2.0, 2.0}, 1.3));
  EXPECT_GT(norm(commandOf(fleet.commandAll(at(1.4)), "a").velocity), 0.05);
  ASSERT_TRUE(fleet.setPlan("a", planning::GoalPlan::stop()));
  EXPECT_EQ(norm(commandOf(fleet.commandAll(at(1.5)), "a").velocity), 0.0) << "a stop plan gets zero";
}

TEST(RobotFleet, TheOtherRobotsConfiguredRadiusReachesThePlanner) {
  // a cruises east along y = 5 toward (9, 5); b stands still 3 m ahead, 0.9 m off a's line. With
  // b's radius 0.3 the two discs (0.6 m together) pass clear and a barely turns (the planner's
  // margins); with 1.2 (1.5 m together) they would meet, and a turns away from b (b is at +y).
  const auto sideways = [](double b_radius_m) {
    RobotFleet fleet(twoRobots(b_radius_m));
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(fleet.observePose("a", {2.0 + 0.05 * i, 5.0}, 0.1 * i));  // 0.5 m/s east
      EXPECT_TRUE(fleet.observePose("b", {5.1, 5.9}, 0.1 * i));
    }
    fleet.setPlan("a", planning::GoalPlan::single({9.0, 5.0}));
    const Vec2 v = commandOf(fleet.commandAll(at(0.3)), "a").velocity;
    EXPECT_GT(v.x, 0.3) << "still heads for its goal";
    return v.y;
  };
  const double small = sideways(0.3), large = sideways(1.2);
  EXPECT_LT(large, small - 0.03) << "b's configured radius must reach a's planner (sideways " << small << " vs "
                                 << large << " m/s)";
}

TEST(RobotFleet, AStandbyPlansNothingForDdsRobotsAndMovesNoCycle) {
  RobotFleet fleet(twoRobots());
  ASSERT_TRUE(fleet.observePose("a", {1.0, 1.0}, 0.0));
  const auto cycle = planning::GoalPlan::cycle({{1.0, 1.0}, {9.0, 9.0}});
  ASSERT_TRUE(fleet.setPlan("a", cycle));
  fleet.setExternalDriven(false);
  EXPECT_TRUE(fleet.commandAll(at(0.1)).empty());
  EXPECT_EQ(*fleet.planOf("a"), cycle) << "at the first goal, but the driver moves the cycle on";
  EXPECT_EQ(fleet.statuses("dds")[0].floor_place, "free") << "where it stands is still judged";
  fleet.setExternalDriven(true);
  const auto commands = fleet.commandAll(at(0.2));
  EXPECT_NE(*fleet.planOf("a"), cycle) << "driving: reached, the cycle moves on";
  EXPECT_EQ(*commandOf(commands, "a").goal, (Vec2{9.0, 9.0}));
}

TEST(RobotFleet, ADdsRobotsAgentMovesAtItsMeasuredVelocity) {
  // The case: the pipeline's agent for a DDS robot carried the bridge's last command as
  // its velocity. Poses moving at 0.2 m/s, never commanded here: the agent moves at 0.2 m/s.
  Pipeline p(twoRobots());
  SnapshotPtr s;
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(p.setRobotPose("a", {2.0 + 0.02 * i, 3.0}, 10.0 + 0.1 * i));
    s = p.tick();
  }
  ASSERT_TRUE(s);
  bool found = false;
  for (const auto& agent : s->agents)
    if (agent.id == "a") {
      found = true;
      EXPECT_NEAR(agent.velocity.x, 0.2, 1e-9);
      EXPECT_NEAR(agent.velocity.y, 0.0, 1e-9);
    }
  EXPECT_TRUE(found);
  // Its plan is stop: the tick commands it zero, with the tick's site time.
  ASSERT_FALSE(p.lastCommands().empty());
  EXPECT_EQ(commandOf(p.lastCommands(), "a").stamp_s, p.time());
  EXPECT_EQ(norm(commandOf(p.lastCommands(), "a").velocity), 0.0);
  EXPECT_FALSE(p.setRobotPose("a", {0.0, 0.0}, 5.0)) << "older than the newest: dropped";
  EXPECT_EQ(p.fleet()->posesOutOfOrder(), 1u);
}

TEST(RobotFleet, ASimulatedRobotTakesNoPlanFromOutside) {
  SiteConfig site = twoRobots();
  site.robots[1].source = "simulated";
  RobotFleet fleet(site);
  EXPECT_FALSE(fleet.setPlan("b", planning::GoalPlan::stop()));
  EXPECT_FALSE(fleet.setPlan("nobody", planning::GoalPlan::stop()));
  EXPECT_TRUE(fleet.setPlan("a", planning::GoalPlan::stop()));
}

}  // namespace
