// The query goal inference needs: "which velocity would agent j choose this step if its goal
// were g?", answered without copying or stepping the simulation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include "motion/hrvo_simulator.h"
#include "sim/scenarios.h"

namespace intent::motion {
namespace {

std::vector<Vec2> goalGrid() {
  std::vector<Vec2> goals;
  for (int x = -4; x <= 4; ++x)
    for (int y = -4; y <= 4; ++y) goals.push_back({8.0 * x + 0.3, 8.0 * y - 0.1});
  return goals;
}

HrvoSimulator crowdInMotion() {
  HrvoSimulator sim = sim::makeCircle(40);
  for (int s = 0; s < 45; ++s) sim.step();  // velocities and neighbours are non-trivial now
  return sim;
}

TEST(Counterfactual, EqualsAFullStepOfACopiedSimulationForEveryGoal) {
  const HrvoSimulator sim = crowdInMotion();
  const std::vector<Vec2> goals = goalGrid();
  for (std::size_t agent : {0u, 7u, 19u, 33u}) {
    const std::vector<Decision> answers = sim.counterfactualVelocities(agent, goals);
    ASSERT_EQ(answers.size(), goals.size());
    for (std::size_t g = 0; g < goals.size(); ++g) {
      HrvoSimulator copy = sim;  // the paper's literal method
      copy.setGoal(agent, goals[g]);
      copy.step();
      const Vec2 stepped = copy.agent(agent).velocity;
      EXPECT_NEAR(answers[g].velocity.x, stepped.x, 1e-12) << "agent " << agent << " goal " << g;
      EXPECT_NEAR(answers[g].velocity.y, stepped.y, 1e-12) << "agent " << agent << " goal " << g;
    }
  }
}

TEST(Counterfactual, GoalsSharingObstaclesGetBitwiseTheAnswersOfDecidingEachAlone) {
  const HrvoSimulator sim = crowdInMotion();
  const GoalDirectedWorld owned(sim.agents(), sim.walls(), sim.timeStep());
  const WorldView& world = owned.view();
  std::vector<Vec2> goals;
  for (int i = 0; i < 400; ++i) goals.push_back({30.0 * std::cos(0.05 * i), 30.0 * std::sin(0.05 * i) + 0.01 * i});
  DecisionScratch together, alone;
  std::vector<Decision> out(goals.size());
  for (std::size_t agent = 0; agent < sim.agentCount(); ++agent) {
    decideForGoals(world, agent, goals, out, together);
    gatherNeighbourhood(world, agent, alone.hits, alone.neighbourhood);
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const AgentState& self = sim.agent(agent);
      const Vec2 pref = preferredVelocity(self.position, goals[g], self.params.preferred_speed_mps, world.dt_s);
      const Decision d = chooseVelocity(self, alone.neighbourhood, pref, world.dt_s, alone);
      ASSERT_EQ(out[g].velocity, d.velocity) << "agent " << agent << " goal " << g;
      ASSERT_EQ(out[g].collision_free, d.collision_free);
    }
  }
}

TEST(Counterfactual, DifferentGoalsGiveDifferentVelocities) {
  const HrvoSimulator sim = crowdInMotion();
  const std::vector<Vec2> goals{{100, 0}, {-100, 0}, {0, 100}, {0, -100}};
  const auto answers = sim.counterfactualVelocities(3, goals);
  for (std::size_t a = 0; a < goals.size(); ++a)
    for (std::size_t b = a + 1; b < goals.size(); ++b) EXPECT_GT(norm(answers[a].velocity - answers[b].velocity), 0.1);
}

TEST(Counterfactual, DoesNotDependOnEarlierQueriesOrOnOtherAgents) {
  const HrvoSimulator sim = crowdInMotion();
  const std::vector<Vec2> goal{{5.0, 5.0}};
  const Vec2 first = sim.counterfactualVelocities(11, goal).front().velocity;
  for (std::size_t other = 0; other < sim.agentCount(); ++other) (void)sim.counterfactualVelocities(other, goalGrid());
  EXPECT_EQ(sim.counterfactualVelocities(11, goal).front().velocity, first);
}

TEST(Counterfactual, DecisionsDoNotDependOnAgentOrder) {
  // The same crowd listed in another order decides the same velocities, bit for bit.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-12.0, 12.0), vel(-1.0, 1.0);
  std::vector<AgentState> crowd;
  for (int i = 0; i < 60; ++i) {
    AgentParams p;
    p.radius_m = 0.3;
    crowd.push_back({{pos(rng), pos(rng)}, {vel(rng), vel(rng)}, {pos(rng), pos(rng)}, p});
  }
  std::vector<std::size_t> order(crowd.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);

  HrvoSimulator forward({0.1}), shuffled({0.1});
  for (const auto& a : crowd) forward.addAgent(a);
  for (std::size_t i : order) shuffled.addAgent(crowd[i]);
  forward.step();
  shuffled.step();
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(shuffled.agent(k).velocity, forward.agent(order[k]).velocity) << k;
    EXPECT_EQ(shuffled.agent(k).position, forward.agent(order[k]).position) << k;
  }
}

TEST(Determinism, FastAndExhaustiveSearchesStepTheSameCrowd) {
  for (auto scenario : {sim::Scenario::kCircle, sim::Scenario::kLattice}) {
    HrvoSimulator fast = sim::makeScenario(scenario, 100);
    HrvoSimulator exhaustive({fast.timeStep(), SelectionMethod::kExhaustive});
    for (const auto& a : fast.agents()) exhaustive.addAgent(a);
    for (int s = 0; s < 400; ++s) {
      fast.step();
      exhaustive.step();
      for (std::size_t i = 0; i < fast.agentCount(); ++i)
        ASSERT_EQ(fast.agent(i).velocity, exhaustive.agent(i).velocity) << "step " << s << " agent " << i;
    }
  }
}

TEST(Determinism, CircleHundredAfterTwoHundredStepsMatchesTheGoldenState) {
  // A fingerprint of every bit of the state: the same in every build type (Release and the
  // sanitizer build run this test), on every run. Update it only when the model changes on
  // purpose.
  HrvoSimulator sim = sim::makeCircle(100);
  for (int s = 0; s < 200; ++s) sim.step();
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the doubles' bits
  for (const AgentState& a : sim.agents()) {
    for (double v : {a.position.x, a.position.y, a.velocity.x, a.velocity.y}) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      for (int byte = 0; byte < 8; ++byte) {
        hash ^= (bits >> (8 * byte)) & 0xffu;
        hash *= 1099511628211ull;
      }
    }
  }
  EXPECT_EQ(hash, 0x1e09f6f245af35b0ull) << std::hex << "0x" << hash;
}

}  // namespace
}  // namespace intent::motion
