// Walls as line segments, enough to model the paper's 8 x 6 m lab.

#include <gtest/gtest.h>

#include "motion/hrvo_simulator.h"
#include "sim/run_summary.h"

namespace intent::motion {
namespace {

void addRoom(HrvoSimulator& sim, double width, double height) {
  const Vec2 a{0, 0}, b{width, 0}, c{width, height}, d{0, height};
  sim.addWall({a, b});
  sim.addWall({b, c});
  sim.addWall({c, d});
  sim.addWall({d, a});
}

double closestWallDistance(const HrvoSimulator& sim, std::size_t i) {
  double best = 1e9;
  for (const WallSegment& w : sim.walls()) best = std::min(best, distanceToWall(sim.agent(i).position, w));
  return best;
}

TEST(Walls, AnAgentWalkingAtAWallStopsBeforeIt) {
  HrvoSimulator sim({0.1});
  sim.addWall({{-5, 3}, {5, 3}});
  AgentParams p;
  sim.addAgent({{0, 0}, {}, {0, 10}, p});  // goal behind the wall
  for (int s = 0; s < 300; ++s) {
    sim.step();
    ASSERT_GE(closestWallDistance(sim, 0), p.radius_m - 1e-9) << "step " << s;
  }
  EXPECT_GT(sim.agent(0).position.y, 3.0 - p.radius_m - 0.2);  // it did get close
}

TEST(Walls, FourPeopleCrossTheLabWithoutTouchingWallsOrEachOther) {
  // The paper's lab: 8 m by 6 m, people walking between its corners.
  HrvoSimulator sim({0.1});
  addRoom(sim, 8.0, 6.0);
  AgentParams p;
  p.radius_m = 0.3;
  const Vec2 corners[4] = {{1, 1}, {7, 1}, {7, 5}, {1, 5}};
  for (int i = 0; i < 4; ++i) sim.addAgent({corners[i], {}, corners[(i + 2) % 4], p});
  SerialFor serial;
  for (int s = 0; s < 600 && !sim.allReachedGoals(); ++s) {
    sim.step(serial);
    for (std::size_t i = 0; i < sim.agentCount(); ++i)
      ASSERT_GE(closestWallDistance(sim, i), p.radius_m - 1e-9) << "agent " << i << " step " << s;
    ASSERT_GE(sim::separation(sim).min_clearance_m, -1e-9) << "step " << s;
  }
  EXPECT_TRUE(sim.allReachedGoals());
}

}  // namespace
}  // namespace intent::motion
