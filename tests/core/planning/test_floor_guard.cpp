#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <vector>

#include "planning/floor_guard.h"
#include "planning/omni_base.h"

namespace {

using namespace intent;
using planning::FloorPlace;

// The demo site's floor, with its four edges as parseSite adds them to the walls.
const inference::Region kFloor{{0.0, 0.0}, {8.0, 6.0}};
std::vector<motion::WallSegment> floorWalls(std::vector<motion::WallSegment> interior = {}) {
  interior.push_back({{0, 0}, {8, 0}});
  interior.push_back({{8, 0}, {8, 6}});
  interior.push_back({{8, 6}, {0, 6}});
  interior.push_back({{0, 6}, {0, 0}});
  return interior;
}

// How far the robot's disc sticks out of the floor through its worst edge, m (0 when inside).
double outDepth(Vec2 p, double r) {
  const double inside = std::min({p.x - kFloor.min.x, kFloor.max.x - p.x, p.y - kFloor.min.y, kFloor.max.y - p.y});
  return std::max(0.0, r - inside);
}

struct Run {
  Vec2 end;
  double worst_increase_m = 0.0;  // of outDepth, over one step
  double min_separation_m = 1e9;  // from the others' centres
  bool reached = false;
  FloorPlace first = FloorPlace::kFree, last = FloorPlace::kFree;
};

using Others = std::function<std::vector<planning::PlannedAgent>(int step)>;

// The planner at 10 Hz driving an omnidirectional base (as intent-youbot-sim does) from `start`
// at rest toward `goal`, for up to 60 s, among others(step).
Run drive(Vec2 start, Vec2 goal, const std::vector<motion::WallSegment>& walls, const Others& others_at = {}) {
  planning::RobotLimits limits;
  planning::PlannerParams params;
  planning::OmniBaseState base{start, {}};
  Run run;
  for (int step = 0; step < 600; ++step) {
    const auto others = others_at ? others_at(step) : std::vector<planning::PlannedAgent>{};
    for (const auto& o : others)
      run.min_separation_m = std::min(run.min_separation_m, norm(o.position - base.position));
    const auto cmd = planning::planOnFloor({base.position, base.velocity}, goal, others, kFloor, walls, limits, params);
    if (step == 0) run.first = cmd.check.place;
    run.last = cmd.check.place;
    const double before = outDepth(base.position, limits.radius_m);
    base = planning::stepOmniBase(base, cmd.command.velocity, params.dt_s, {});
    run.worst_increase_m = std::max(run.worst_increase_m, outDepth(base.position, limits.radius_m) - before);
    if (cmd.command.reached && norm(base.velocity) < 1e-6) {
      run.reached = true;
      break;
    }
  }
  run.end = base.position;
  return run;
}

// The case: a youbot-sim started at (0, 0), a goal at (1.5, 1.0). Plain HRVO pushed it
// out through the floor's edge and held it at (1.54, -0.41) for good.
TEST(FloorGuard, RobotStartedOnTheCornerReachesItsGoal) {
  const auto run = drive({0.0, 0.0}, {1.5, 1.0}, floorWalls());
  EXPECT_EQ(run.first, FloorPlace::kOutside);
  EXPECT_TRUE(run.reached);
  EXPECT_LT(norm(run.end - Vec2{1.5, 1.0}), 0.2);
  EXPECT_LE(run.worst_increase_m, 1e-9);
  EXPECT_EQ(run.last, FloorPlace::kFree);
}

// Every corner and the middle of every edge, exactly on the boundary, just inside (within the
// radius), and outside by 5 cm and 0.5 m: never driven further out, and at the goal in the end.
TEST(FloorGuard, FromEveryCornerAndEdgeNeverFurtherOutAndReachesTheGoal) {
  const std::vector<Vec2> boundary{{0, 0}, {8, 0}, {8, 6}, {0, 6}, {4, 0}, {8, 3}, {4, 6}, {0, 3}};
  const Vec2 centre{4.0, 3.0};
  const std::vector<Vec2> goals{{1.5, 1.0}, {7.0, 1.2}, {4.0, 5.0}};
  int runs = 0;
  for (const Vec2 b : boundary)
    for (const double inward : {-0.5, -0.05, 0.0, 0.1, 0.25}) {  // m from the boundary, < 0 outside
      const Vec2 out = normalized(b - centre);
      const Vec2 start = b + Vec2{std::abs(out.x) > 0.3 ? (out.x > 0 ? 1.0 : -1.0) : 0.0,
                                  std::abs(out.y) > 0.3 ? (out.y > 0 ? 1.0 : -1.0) : 0.0} *
                                 -inward;
      for (const Vec2 goal : goals) {
        SCOPED_TRACE(testing::Message() << "start (" << start.x << ", " << start.y << ") goal (" << goal.x << ", "
                                        << goal.y << ")");
        const auto run = drive(start, goal, floorWalls());
        EXPECT_LE(run.worst_increase_m, 1e-9);
        EXPECT_TRUE(run.reached);
        EXPECT_LT(norm(run.end - goal), 0.2);
        ++runs;
      }
    }
  EXPECT_EQ(runs, 8 * 5 * 3);
}

// A goal in the corner: the robot gets as close as its disc allows and never leaves the floor.
TEST(FloorGuard, GoalInTheCornerKeepsTheDiscOnTheFloor) {
  const auto run = drive({2.0, 2.0}, {0.0, 0.0}, floorWalls());
  EXPECT_LE(run.worst_increase_m, 1e-9);
  EXPECT_LE(outDepth(run.end, 0.3), 0.05);  // the planner's colliding-wall margin, at most
}

// Outside, with a person walking along the edge across its way back in: it yields to them
// (discs never overlap), gets back onto the floor behind them and reaches its goal.
TEST(FloorGuard, WayBackYieldsToAPerson) {
  planning::PlannerParams params;
  const Others person = [&](int step) {
    planning::PlannedAgent p;
    const Vec2 v{0.0, 0.5};
    p.position = Vec2{0.6, 1.5} + v * (step * params.dt_s);
    p.velocity = v;
    for (int k = 1; k <= 20; ++k) p.predicted.push_back(p.position + v * (k * params.prediction_step_s));
    return std::vector<planning::PlannedAgent>{p};
  };
  const auto run = drive({-0.4, 3.0}, {4.0, 3.0}, floorWalls(), person);
  EXPECT_EQ(run.first, FloorPlace::kOutside);
  EXPECT_TRUE(run.reached);
  EXPECT_LE(run.worst_increase_m, 1e-9);
  EXPECT_GE(run.min_separation_m, 0.6 - 0.05);  // robot 0.3 + person 0.3, HRVO's few-cm margin
}

TEST(FloorGuard, InsideAnInteriorWallsClearanceMovesAwayFromIt) {
  const auto walls = floorWalls({{{4.0, 1.0}, {4.0, 5.0}}});
  const auto check = planning::checkFloor({4.1, 3.0}, 0.3, kFloor, walls);
  EXPECT_EQ(check.place, FloorPlace::kInClearance);
  EXPECT_NE(check.reason.find("wall (4.00, 1.00)-(4.00, 5.00)"), std::string::npos) << check.reason;
  // Heading for a goal behind the wall: the first command does not close on it.
  const auto cmd = planning::planOnFloor({{4.1, 3.0}, {}}, {1.0, 3.0}, {}, kFloor, walls, {});
  EXPECT_GE(cmd.command.velocity.x, 0.0);
  const auto run = drive({4.1, 3.0}, {7.0, 3.0}, walls);
  EXPECT_TRUE(run.reached);
}

TEST(FloorGuard, ChecksSayWhereAndWhy) {
  const auto walls = floorWalls();
  EXPECT_EQ(planning::checkFloor({4, 3}, 0.3, kFloor, walls).place, FloorPlace::kFree);
  EXPECT_TRUE(planning::checkFloor({4, 3}, 0.3, kFloor, walls).reason.empty());
  EXPECT_EQ(planning::checkFloor({4, 0.2}, 0.3, kFloor, walls).place, FloorPlace::kInClearance);
  const auto corner = planning::checkFloor({0, 0}, 0.3, kFloor, walls);
  EXPECT_EQ(corner.place, FloorPlace::kOutside);
  EXPECT_EQ(corner.free_point, (Vec2{0.3, 0.3}));
  EXPECT_NE(corner.reason.find("steering back to (0.30, 0.30)"), std::string::npos) << corner.reason;
  const auto beyond = planning::checkFloor({1.54, -0.41}, 0.3, kFloor, walls);
  EXPECT_EQ(beyond.place, FloorPlace::kOutside);
  EXPECT_EQ(beyond.free_point, (Vec2{1.54, 0.3}));
  EXPECT_STREQ(planning::floorPlaceName(beyond.place), "outside");
}

TEST(FloorGuard, FloorTooSmallForTheRobotStopsIt) {
  const inference::Region narrow{{0.0, 0.0}, {0.5, 6.0}};
  const auto cmd = planning::planOnFloor({{0.25, 3.0}, {0.2, 0.0}}, {0.25, 5.0}, {}, narrow, {}, {});
  EXPECT_EQ(cmd.check.place, FloorPlace::kStopped);
  EXPECT_EQ(cmd.command.velocity, (Vec2{}));
  EXPECT_NE(cmd.check.reason.find("cannot hold"), std::string::npos);
}

}  // namespace
