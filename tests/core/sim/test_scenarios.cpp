// The behaviours a crowd model must show, on the standard scenarios.

#include <gtest/gtest.h>

#include "sim/run_summary.h"
#include "sim/scenarios.h"

namespace intent::sim {
namespace {

using motion::AgentParams;
using motion::HrvoSimulator;

// Side on which `other` passes, seen from `self` walking along `heading`: +1 left, -1 right.
int passingSide(Vec2 self, Vec2 heading, Vec2 other) { return det(heading, other - self) > 0 ? 1 : -1; }

void expectCleanSwap(double lateral_offset_m) {
  HrvoSimulator sim = makeSwap(lateral_offset_m);
  const Vec2 heading_a = sim.agent(0).goal - sim.agent(0).position;
  const Vec2 heading_b = sim.agent(1).goal - sim.agent(1).position;
  SerialFor serial;
  double closest = 1e9;
  int side_a = 0, side_b = 0;
  std::size_t steps = 0;
  for (; steps < 2000 && !sim.allReachedGoals(); ++steps) {
    sim.step(serial);
    const Vec2 a = sim.agent(0).position, b = sim.agent(1).position;
    const double d = norm(a - b);
    ASSERT_GE(d, 3.0) << "overlap at step " << steps;
    if (d < closest) {
      closest = d;
      side_a = passingSide(a, heading_a, b);
      side_b = passingSide(b, heading_b, a);
    }
  }
  EXPECT_TRUE(sim.allReachedGoals()) << "after " << steps << " steps";
  EXPECT_EQ(side_a, side_b) << "they passed on opposite sides";
}

TEST(Swap, NeverOverlapBothArrivePassOnTheSameSide) { expectCleanSwap(0.0); }
TEST(Swap, SameWithTheMirrorSymmetryBroken) {
  expectCleanSwap(0.1);
  expectCleanSwap(-0.37);
}

TEST(Circle, TenAgentsNeverOverlapAndAllArrive) {
  HrvoSimulator sim = makeCircle(10);
  SerialFor serial;
  const RunSummary r = runToEnd(sim, defaultStepBudget(sim), serial);
  EXPECT_TRUE(r.all_reached);
  EXPECT_GE(r.worst.min_clearance_m, 0.0) << "min separation " << r.worst.min_separation_m;
}

TEST(Circle, HundredAgentsAllArriveKeepingNinetyPercentOfTheirRadii) {
  HrvoSimulator sim = makeCircle(100);
  SerialFor serial;
  const RunSummary r = runToEnd(sim, defaultStepBudget(sim), serial);
  EXPECT_TRUE(r.all_reached) << r.steps << " steps";
  EXPECT_GE(r.worst.min_separation_m, 0.9 * r.worst.sum_radii_m);
  EXPECT_DOUBLE_EQ(r.worst.sum_radii_m, 3.0);
}

TEST(Unobstructed, AnAgentAloneMovesLikeAConstantVelocityModel) {
  HrvoSimulator sim({0.1});
  AgentParams p;
  p.max_acceleration_mps2 = motion::kUnlimited;
  const Vec2 start{1, 2}, goal{31, 42};
  sim.addAgent({start, {}, goal, p});
  const Vec2 expected_velocity = normalized(goal - start) * p.preferred_speed_mps;
  for (int s = 1; s <= 200; ++s) {
    sim.step();
    const Vec2 expected = start + expected_velocity * (0.1 * s);
    ASSERT_NEAR(sim.agent(0).position.x, expected.x, 1e-9) << s;
    ASSERT_NEAR(sim.agent(0).position.y, expected.y, 1e-9) << s;
    ASSERT_NEAR(norm(sim.agent(0).velocity), p.preferred_speed_mps, 1e-12);
  }
}

TEST(Unobstructed, WithAnAccelerationLimitItReachesPreferredSpeedAndStaysThere) {
  HrvoSimulator sim({0.1});
  AgentParams p;  // 4 m/s^2: 1.3 m/s after 0.325 s
  sim.addAgent({{0, 0}, {}, {100, 0}, p});
  for (int s = 0; s < 4; ++s) sim.step();
  for (int s = 0; s < 100; ++s) {
    sim.step();
    ASSERT_NEAR(sim.agent(0).velocity.x, 1.3, 1e-12);
    ASSERT_NEAR(sim.agent(0).velocity.y, 0.0, 1e-12);
  }
}

TEST(Acceleration, TheLimitHoldsEveryStepForEveryAgent) {
  for (double limit : {0.5, 2.0}) {
    HrvoSimulator sim = makeCircle(30);
    HrvoSimulator limited({sim.timeStep()});
    for (auto a : sim.agents()) {
      a.params.max_acceleration_mps2 = limit;
      limited.addAgent(a);
    }
    const double max_change = limit * limited.timeStep();
    for (int s = 0; s < 600; ++s) {
      std::vector<Vec2> before;
      for (const auto& a : limited.agents()) before.push_back(a.velocity);
      limited.step();
      for (std::size_t i = 0; i < limited.agentCount(); ++i)
        ASSERT_LE(norm(limited.agent(i).velocity - before[i]), max_change * (1 + 1e-12))
            << "agent " << i << " step " << s;
    }
  }
}

TEST(Lattice, WhenEveryDirectionIsBlockedHrvoStandsStillRatherThanCollide) {
  // 1 m gaps between 1.5 m discs: each agent's four nearest neighbours' cones (half-angle
  // asin(3/4) = 48.6 deg) cover every heading, and with everyone at rest standing still is the
  // only velocity that collides with nobody. HRVO's cones have no time horizon, so it waits.
  HrvoSimulator sim = makeLattice(25);
  SerialFor serial;
  const RunSummary r = runToEnd(sim, 400, serial);
  EXPECT_FALSE(r.all_reached);
  EXPECT_EQ(r.boxed_in_decisions, 0u);
  EXPECT_DOUBLE_EQ(r.worst.min_separation_m, 4.0);
}

TEST(Lattice, WithRoomToPassTheCrowdCrossesWithoutOverlap) {
  HrvoSimulator tight = makeLattice(25);
  HrvoSimulator sim({tight.timeStep()});
  for (auto a : tight.agents()) {
    a.params.radius_m = 0.5;  // 3 m gaps
    a.params.goal_radius_m = 0.5;
    sim.addAgent(a);
  }
  SerialFor serial;
  const RunSummary r = runToEnd(sim, defaultStepBudget(sim), serial);
  EXPECT_TRUE(r.all_reached) << r.steps;
  EXPECT_GE(r.worst.min_separation_m, 0.9 * r.worst.sum_radii_m);
}

TEST(Scenarios, NamesRoundTrip) {
  for (Scenario s : {Scenario::kSwap, Scenario::kCircle, Scenario::kLattice})
    EXPECT_EQ(parseScenario(scenarioName(s)), s);
  EXPECT_FALSE(parseScenario("ring"));
}

}  // namespace
}  // namespace intent::sim
