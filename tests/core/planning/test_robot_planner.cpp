#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "planning/goal_plan.h"
#include "planning/omni_base.h"
#include "planning/robot_planner.h"

namespace {

using namespace intent;
using planning::PlannedAgent;

struct CrossingRun {
  std::vector<Vec2> robot;  // per step
  double min_separation_m = 1e9;
  double max_speed_mps = 0.0;
  double max_dv_mps = 0.0;
  bool reached = false;
};

// A robot crossing the floor left to right while a person walks bottom to top across its path,
// timed so that they meet in the middle. The person ignores the robot (a worst case: people do
// not always yield); their predicted path is their straight walk, as inference would predict it
// for a person heading to a goal straight ahead.
CrossingRun crossing(bool with_prediction) {
  planning::RobotLimits limits;
  planning::PlannerParams params;
  planning::RobotState robot{{0.0, 0.0}, {}};
  const Vec2 goal{6.0, 0.0};
  Vec2 person{3.0, -3.0};
  const Vec2 person_v{0.0, 0.6};
  CrossingRun run;
  for (int step = 0; step < 400; ++step) {
    PlannedAgent p;
    p.position = person;
    // With a prediction only the path says where they go (observed velocity zero: a person who
    // just set off); without one the planner is blind to it, as a planner ignoring inference is.
    p.velocity = Vec2{};
    if (with_prediction)
      for (int k = 1; k <= 20; ++k) p.predicted.push_back(person + person_v * (k * params.prediction_step_s));
    const std::vector<PlannedAgent> others{p};
    const auto cmd = planning::planStep(robot, goal, others, {}, limits, params);
    run.max_speed_mps = std::max(run.max_speed_mps, norm(cmd.velocity));
    run.max_dv_mps = std::max(run.max_dv_mps, norm(cmd.velocity - robot.velocity));
    robot.velocity = cmd.velocity;
    robot.position = robot.position + cmd.velocity * params.dt_s;
    person = person + person_v * params.dt_s;
    run.robot.push_back(robot.position);
    run.min_separation_m = std::min(run.min_separation_m, norm(robot.position - person));
    if (cmd.reached && norm(cmd.velocity) < 1e-9) {
      run.reached = true;
      break;
    }
  }
  return run;
}

TEST(RobotPlanner, AvoidsAPersonWalkingAcrossItsPathFromThePrediction) {
  const CrossingRun run = crossing(true);
  EXPECT_TRUE(run.reached);
  // Discs of 0.3 m each: they must never overlap.
  EXPECT_GT(run.min_separation_m, 0.6);
  const planning::RobotLimits limits;
  EXPECT_LE(run.max_speed_mps, limits.max_speed_mps + 1e-12);
  EXPECT_LE(run.max_dv_mps, limits.max_acceleration_mps2 * 0.1 + 1e-9);
}

TEST(RobotPlanner, UsesThePredictionNotOnlyThePresent) {
  const CrossingRun informed = crossing(true);
  const CrossingRun blind = crossing(false);
  EXPECT_GT(informed.min_separation_m, 0.6);
  // Blind to where the person is going, the robot reacts late and passes closer (measured:
  // 0.62 m blind, 0.75 m with the prediction, discs touching at 0.6 m).
  EXPECT_LT(blind.min_separation_m, informed.min_separation_m);
}

TEST(RobotPlanner, IsDeterministic) {
  const CrossingRun a = crossing(true);
  const CrossingRun b = crossing(true);
  ASSERT_EQ(a.robot.size(), b.robot.size());
  for (std::size_t i = 0; i < a.robot.size(); ++i) {
    EXPECT_EQ(a.robot[i].x, b.robot[i].x);
    EXPECT_EQ(a.robot[i].y, b.robot[i].y);
  }
}

TEST(RobotPlanner, StopsAtTheGoalAndStaysThere) {
  planning::RobotLimits limits;
  planning::RobotState robot{{1.0, 1.0}, {}};
  const auto cmd = planning::planStep(robot, {1.05, 1.0}, {}, {}, limits);
  EXPECT_TRUE(cmd.reached);
  EXPECT_EQ(norm(cmd.velocity), 0.0);
}

TEST(GoalPlan, CyclesClockwiseFromTheNearestGoal) {
  // A square's corners given in counter-clockwise order.
  const std::vector<Vec2> corners{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const auto tour = planning::clockwiseTour(corners, {3.9, 0.2});
  ASSERT_EQ(tour.size(), 4u);
  EXPECT_EQ(tour[0].x, 4.0);
  EXPECT_EQ(tour[0].y, 0.0);
  EXPECT_EQ(tour[1].x, 0.0);  // clockwise from (4,0) about (2,2): (0,0), then (0,4), (4,4)
  EXPECT_EQ(tour[1].y, 0.0);
  EXPECT_EQ(tour[2].y, 4.0);
  EXPECT_EQ(tour[3].x, 4.0);
  auto plan = planning::GoalPlan::cycle(tour);
  plan.advance({1.0, 1.0}, 0.2);  // nowhere near: stays
  EXPECT_EQ(plan.index(), 0u);
  plan.advance({4.0, 0.1}, 0.2);
  EXPECT_EQ(plan.index(), 1u);
  for (int i = 0; i < 3; ++i) plan.advance(*plan.current(), 0.2);
  EXPECT_EQ(plan.index(), 0u);  // round again
  EXPECT_FALSE(planning::GoalPlan::stop().current());
  EXPECT_THROW(planning::GoalPlan::cycle({}), std::invalid_argument);
}

TEST(OmniBase, FollowsWithinItsLimitsAndRefusesNaN) {
  planning::OmniBaseLimits limits;
  planning::OmniBaseState s{};
  s = planning::stepOmniBase(s, {5.0, 0.0}, 0.1, limits);
  EXPECT_NEAR(s.velocity.x, 0.1, 1e-12);  // 1 m/s² for 0.1 s
  for (int i = 0; i < 100; ++i) s = planning::stepOmniBase(s, {5.0, 0.0}, 0.1, limits);
  EXPECT_NEAR(s.velocity.x, limits.max_speed_mps, 1e-12);
  s = planning::stepOmniBase(s, {std::nan(""), 0.0}, 0.1, limits);
  EXPECT_NEAR(s.velocity.x, limits.max_speed_mps - 0.1, 1e-12);  // braking toward zero
}

}  // namespace
