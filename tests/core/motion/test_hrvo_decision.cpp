// One HRVO decision as a function of a WorldView: decide, decideForGoals, chooseVelocity,
// limitAcceleration and gatherNeighbourhood called directly, without the simulator.

#include "motion/hrvo_decision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <vector>

namespace intent::motion {
namespace {

constexpr double kDt = 0.1;

// A crowd with non-trivial velocities, some discs overlapping, and two walls through it.
struct Crowd {
  std::vector<AgentState> agents;
  std::vector<WallSegment> walls{{{-3.0, -6.0}, {-3.0, 2.0}}, {{1.0, 4.0}, {6.0, 4.5}}};
};

Crowd randomCrowd(std::size_t n, double half_width_m, std::uint64_t seed, std::size_t max_neighbours = 10) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-half_width_m, half_width_m), vel(-1.2, 1.2), goal(-20.0, 20.0);
  Crowd crowd;
  for (std::size_t i = 0; i < n; ++i) {
    AgentParams p;
    p.max_neighbours = max_neighbours;
    p.uncertainty_offset_mps = i % 3 == 0 ? 0.05 : 0.0;
    crowd.agents.push_back({{pos(rng), pos(rng)}, {vel(rng), vel(rng)}, {goal(rng), goal(rng)}, p});
  }
  return crowd;
}

std::vector<Decision> decideAll(const WorldView& world, const std::vector<std::size_t>& order, DecisionScratch& scratch,
                                SelectionMethod method = SelectionMethod::kFast) {
  std::vector<Decision> out(world.agents.size());
  for (std::size_t i : order) out[i] = decide(world, i, scratch, method);
  return out;
}

void expectBitwiseEqual(const std::vector<Decision>& a, const std::vector<Decision>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].velocity, b[i].velocity) << "agent " << i;
    EXPECT_EQ(a[i].collision_free, b[i].collision_free) << "agent " << i;
  }
}

std::vector<Vec2> goalRing(std::size_t count) {
  // Goals all round, and a cluster of nearby goals that share every neighbour's apex.
  std::vector<Vec2> goals;
  for (std::size_t g = 0; g < count; ++g) {
    const double angle = 0.37 * static_cast<double>(g);
    goals.push_back({15.0 * std::cos(angle), 15.0 * std::sin(angle)});
  }
  for (int g = 0; g < 8; ++g) goals.push_back({30.0, 0.1 * g});
  return goals;
}

TEST(HrvoDecision, IsAPureFunctionOfTheViewWhateverOrderAgentsAreDecidedIn) {
  const Crowd crowd = randomCrowd(50, 5.0, 11);
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  std::vector<std::size_t> forward(crowd.agents.size());
  std::iota(forward.begin(), forward.end(), 0);
  std::vector<std::size_t> reversed(forward.rbegin(), forward.rend());
  std::vector<std::size_t> shuffled = forward;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(5));

  DecisionScratch scratch;
  const auto reference = decideAll(owned.view(), forward, scratch);
  // A scratch full of another world's neighbours, walls and candidates.
  const Crowd other = randomCrowd(120, 3.0, 99, 30);
  const GoalDirectedWorld other_world(other.agents, other.walls, kDt);
  DecisionScratch dirty;
  std::vector<Decision> sink(40);
  decideForGoals(other_world.view(), 7, goalRing(32), sink, dirty);
  (void)decide(other_world.view(), 3, dirty, SelectionMethod::kExhaustive);
  expectBitwiseEqual(decideAll(owned.view(), reversed, dirty), reference);
  expectBitwiseEqual(decideAll(owned.view(), shuffled, scratch), reference);
  // A fresh scratch per agent.
  std::vector<Decision> fresh(crowd.agents.size());
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    DecisionScratch own;
    fresh[i] = decide(owned.view(), i, own);
  }
  expectBitwiseEqual(fresh, reference);
  // Not everyone walks on as they like: the decisions do avoid someone.
  std::size_t changed = 0;
  for (std::size_t i = 0; i < reference.size(); ++i)
    changed += norm(reference[i].velocity - owned.view().preferred_velocities[i]) > 1e-6;
  EXPECT_GT(changed, reference.size() / 4);
}

TEST(HrvoDecision, FastAndExhaustiveSearchesDecideTheSame) {
  const Crowd crowd = randomCrowd(60, 4.0, 23);
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  std::vector<std::size_t> order(crowd.agents.size());
  std::iota(order.begin(), order.end(), 0);
  DecisionScratch a, b;
  expectBitwiseEqual(decideAll(owned.view(), order, a, SelectionMethod::kFast),
                     decideAll(owned.view(), order, b, SelectionMethod::kExhaustive));
  const std::vector<Vec2> goals = goalRing(24);
  std::vector<Decision> fast(goals.size()), exhaustive(goals.size());
  for (std::size_t agent : {0u, 13u, 41u}) {
    decideForGoals(owned.view(), agent, goals, fast, a, SelectionMethod::kFast);
    decideForGoals(owned.view(), agent, goals, exhaustive, b, SelectionMethod::kExhaustive);
    expectBitwiseEqual(fast, exhaustive);
  }
}

// decideForGoals against chooseVelocity for each goal alone, with the preferred velocity
// toward that goal.
void expectGoalsMatchOneByOne(const WorldView& world, std::size_t agent, const std::vector<Vec2>& goals,
                              SelectionMethod method) {
  DecisionScratch together, alone;
  std::vector<Decision> out(goals.size());
  decideForGoals(world, agent, goals, out, together, method);
  gatherNeighbourhood(world, agent, alone.hits, alone.neighbourhood);
  const AgentState& self = world.agents[agent];
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Vec2 preferred = preferredVelocity(self.position, goals[g], self.params.preferred_speed_mps, world.dt_s);
    const Decision d = chooseVelocity(self, alone.neighbourhood, preferred, world.dt_s, alone, method);
    ASSERT_EQ(out[g].velocity, d.velocity) << "agent " << agent << " goal " << g;
    ASSERT_EQ(out[g].collision_free, d.collision_free) << "agent " << agent << " goal " << g;
  }
}

TEST(HrvoDecision, DecideForGoalsEqualsChoosingForEachGoalAloneBitForBit) {
  const Crowd crowd = randomCrowd(50, 5.0, 31);
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  const std::vector<Vec2> goals = goalRing(40);
  // The goal set has both paths: goals alone in their apex pattern and groups sharing one
  // SharedSelection (4 or more with the same pattern).
  std::size_t shared_groups = 0, singles = 0;
  for (std::size_t agent = 0; agent < crowd.agents.size(); agent += 7) {
    DecisionScratch probe;
    gatherNeighbourhood(owned.view(), agent, probe.hits, probe.neighbourhood);
    std::map<std::vector<bool>, std::size_t> pattern_count;
    const AgentState& self = crowd.agents[agent];
    for (const Vec2& goal : goals) {
      const Vec2 v = preferredVelocity(self.position, goal, self.params.preferred_speed_mps, kDt);
      std::vector<bool> pattern;
      for (const NeighbourObstacle& n : probe.neighbourhood.agents) pattern.push_back(n.takesCcwApex(v));
      ++pattern_count[pattern];
    }
    for (const auto& [pattern, count] : pattern_count) (count >= 4 ? shared_groups : singles) += 1;
  }
  EXPECT_GT(shared_groups, 0u);
  EXPECT_GT(singles, 0u);
  for (std::size_t agent = 0; agent < crowd.agents.size(); agent += 7) {
    expectGoalsMatchOneByOne(owned.view(), agent, goals, SelectionMethod::kFast);
    expectGoalsMatchOneByOne(owned.view(), agent, goals, SelectionMethod::kExhaustive);
  }
  // A goal at the agent's own position (preferred velocity zero) and its own goal (the answer
  // decide() gives).
  const AgentState& self = crowd.agents[4];
  expectGoalsMatchOneByOne(owned.view(), 4, {self.position, self.goal}, SelectionMethod::kFast);
  DecisionScratch scratch;
  std::vector<Decision> own(1);
  decideForGoals(owned.view(), 4, std::vector<Vec2>{self.goal}, own, scratch);
  EXPECT_EQ(own[0].velocity, decide(owned.view(), 4, scratch).velocity);
}

TEST(HrvoDecision, DecideForGoalsWithMoreThanSixtyFourNeighboursStillMatches) {
  // Beyond 64 neighbours the apex signature no longer fits a word; the goals are decided one
  // by one and must give the same answers.
  Crowd crowd = randomCrowd(70, 12.0, 47, 80);  // sparse, so that the searches stay quick
  for (AgentState& a : crowd.agents) a.params.neighbour_distance_m = 50.0;
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  DecisionScratch scratch;
  gatherNeighbourhood(owned.view(), 0, scratch.hits, scratch.neighbourhood);
  ASSERT_GT(scratch.neighbourhood.agents.size(), 64u);
  expectGoalsMatchOneByOne(owned.view(), 0, goalRing(12), SelectionMethod::kFast);
}

TEST(HrvoDecision, TheChangeOfVelocityIsLimitedToMaxAccelerationTimesDt) {
  AgentState self{{0.0, 0.0}, {0.0, 0.0}, {}, AgentParams{}};  // 4 m/s^2
  const Decision from_rest = limitAcceleration(self, {{3.0, 4.0}, true}, 0.25);
  EXPECT_NEAR(from_rest.velocity.x, 0.6, 1e-15);
  EXPECT_NEAR(from_rest.velocity.y, 0.8, 1e-15);
  EXPECT_TRUE(from_rest.collision_free);
  // It is the change that is shortened, not the velocity: reversing from (1, 0) at 0.1 s.
  self.velocity = {1.0, 0.0};
  const Decision reverse = limitAcceleration(self, {{-1.0, 0.0}, false}, 0.1);
  EXPECT_NEAR(reverse.velocity.x, 0.6, 1e-15);
  EXPECT_EQ(reverse.velocity.y, 0.0);
  EXPECT_FALSE(reverse.collision_free);  // the selection's verdict passes through
  // Within the limit: the chosen velocity exactly.
  EXPECT_EQ(limitAcceleration(self, {{1.2, 0.1}, true}, 0.1).velocity, (Vec2{1.2, 0.1}));
  self.params.max_acceleration_mps2 = kUnlimited;
  EXPECT_EQ(limitAcceleration(self, {{-2.0, 0.0}, true}, 0.1).velocity, (Vec2{-2.0, 0.0}));
}

TEST(HrvoDecision, EveryDecisionInACrowdRespectsTheAccelerationLimit) {
  const Crowd crowd = randomCrowd(50, 4.0, 59);
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  DecisionScratch scratch;
  for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
    const Decision d = decide(owned.view(), i, scratch);
    const AgentState& a = crowd.agents[i];
    EXPECT_LE(norm(d.velocity - a.velocity), a.params.max_acceleration_mps2 * kDt + 1e-12) << i;
  }
  // A lone agent at rest speeds up by 0.4 m/s toward its goal, not to its preferred 1.3 m/s.
  const std::vector<AgentState> lone{{{0.0, 0.0}, {}, {10.0, 0.0}, AgentParams{}}};
  const GoalDirectedWorld alone(lone, {}, kDt);
  const Decision first = decide(alone.view(), 0, scratch);
  EXPECT_NEAR(first.velocity.x, 0.4, 1e-15);
  EXPECT_EQ(first.velocity.y, 0.0);
  EXPECT_TRUE(first.collision_free);
}

// Steps agents with decide() in two phases (all decide from the same view, then all move) and
// returns the smallest centre distance seen.
double walkHeadOn(std::vector<AgentState>& agents, int steps, bool& always_free) {
  double closest = 1e9;
  always_free = true;
  for (int s = 0; s < steps; ++s) {
    std::vector<Decision> decisions(agents.size());
    {
      const GoalDirectedWorld world(agents, {}, kDt);
      DecisionScratch scratch;
      for (std::size_t i = 0; i < agents.size(); ++i) decisions[i] = decide(world.view(), i, scratch);
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
      agents[i].velocity = decisions[i].velocity;
      agents[i].position += decisions[i].velocity * kDt;
      always_free &= decisions[i].collision_free;
    }
    closest = std::min(closest, norm(agents[0].position - agents[1].position));
  }
  return closest;
}

TEST(HrvoDecision, TwoAgentsHeadOnPassWithoutTouching) {
  for (const double offset : {0.0, 0.05, 0.3}) {
    std::vector<AgentState> agents{{{-5.0, 0.0}, {}, {5.0, offset}, AgentParams{}},
                                   {{5.0, offset}, {}, {-5.0, 0.0}, AgentParams{}}};
    bool always_free = false;
    const double closest = walkHeadOn(agents, 150, always_free);
    EXPECT_GE(closest, 2 * AgentParams{}.radius_m - 1e-9) << "offset " << offset;
    EXPECT_TRUE(always_free) << "offset " << offset;
    // And they got where they were going.
    EXPECT_LT(norm(agents[0].position - agents[0].goal), 0.5) << "offset " << offset;
    EXPECT_LT(norm(agents[1].position - agents[1].goal), 0.5) << "offset " << offset;
  }
}

TEST(HrvoDecision, HeadOnWithoutOthersInTheViewTheyWouldCollide) {
  // The control for the test above: each deciding alone, they walk straight through each other.
  std::vector<AgentState> a{{{-5.0, 0.0}, {}, {5.0, 0.0}, AgentParams{}}};
  std::vector<AgentState> b{{{5.0, 0.0}, {}, {-5.0, 0.0}, AgentParams{}}};
  double closest = 1e9;
  for (int s = 0; s < 150; ++s) {
    for (auto* one : {&a, &b}) {
      const GoalDirectedWorld world(*one, {}, kDt);
      DecisionScratch scratch;
      const Decision d = decide(world.view(), 0, scratch);
      (*one)[0].velocity = d.velocity;
      (*one)[0].position += d.velocity * kDt;
    }
    closest = std::min(closest, norm(a[0].position - b[0].position));
  }
  EXPECT_LT(closest, 0.2);
}

TEST(HrvoDecision, AnAgentBoxedInHasNoCollisionFreeVelocity) {
  const AgentParams p;  // radius 0.3: neighbours 0.5 away overlap it
  std::vector<AgentState> boxed{{{0.0, 0.0}, {}, {10.0, 0.0}, p},
                                {{0.5, 0.0}, {}, {0.5, 0.0}, p},
                                {{-0.5, 0.0}, {}, {-0.5, 0.0}, p},
                                {{0.0, 0.5}, {}, {0.0, 0.5}, p},
                                {{0.0, -0.5}, {}, {0.0, -0.5}, p}};
  DecisionScratch scratch;
  {
    const GoalDirectedWorld world(boxed, {}, kDt);
    EXPECT_FALSE(decide(world.view(), 0, scratch).collision_free);
    EXPECT_FALSE(decide(world.view(), 0, scratch, SelectionMethod::kExhaustive).collision_free);
  }
  // Without the neighbours at -x and -y it can get out, away from the other two.
  boxed.erase(boxed.begin() + 4);
  boxed.erase(boxed.begin() + 2);
  {
    const GoalDirectedWorld world(boxed, {}, kDt);
    const Decision d = decide(world.view(), 0, scratch);
    EXPECT_TRUE(d.collision_free);
    EXPECT_LT(d.velocity.x, 0.0);
    EXPECT_LT(d.velocity.y, 0.0);
  }
  // Between two walls narrower than its disc.
  const std::vector<AgentState> squeezed{{{0.0, 0.0}, {}, {0.0, 10.0}, p}};
  const std::vector<WallSegment> walls{{{-0.2, -5.0}, {-0.2, 5.0}}, {{0.2, -5.0}, {0.2, 5.0}}};
  const GoalDirectedWorld between(squeezed, walls, kDt);
  EXPECT_FALSE(decide(between.view(), 0, scratch).collision_free);
}

TEST(HrvoDecision, TheNeighbourhoodIsTheNearestWithinRangeAndTheWallsInRange) {
  AgentParams p;
  p.neighbour_distance_m = 3.0;
  p.max_neighbours = 2;
  const std::vector<AgentState> agents{{{0.0, 0.0}, {}, {5.0, 0.0}, p},
                                       {{2.5, 0.0}, {}, {}, p},
                                       {{0.0, 1.0}, {}, {}, p},
                                       {{0.0, -2.0}, {}, {}, p},
                                       {{4.0, 0.0}, {}, {}, p}};
  const std::vector<WallSegment> walls{{{-1.0, 2.0}, {1.0, 2.0}}, {{-10.0, 5.0}, {10.0, 5.0}}};
  const GoalDirectedWorld world(agents, walls, kDt);
  DecisionScratch scratch;
  gatherNeighbourhood(world.view(), 0, scratch.hits, scratch.neighbourhood);
  // Agents 2 (1 m) and 3 (2 m); 1 (2.5 m) is cut by max_neighbours, 4 by the distance.
  ASSERT_EQ(scratch.hits.size(), 2u);
  EXPECT_EQ(scratch.hits[0].index, 2u);
  EXPECT_EQ(scratch.hits[1].index, 3u);
  EXPECT_EQ(scratch.neighbourhood.agents.size(), 2u);
  EXPECT_EQ(scratch.neighbourhood.agents[0].relative_position, (Vec2{0.0, 1.0}));
  EXPECT_EQ(scratch.neighbourhood.walls.size(), 1u);  // the wall 5 m away is out of range
  // Gathering again for another agent replaces, not appends.
  gatherNeighbourhood(world.view(), 4, scratch.hits, scratch.neighbourhood);
  EXPECT_EQ(scratch.neighbourhood.walls.size(), 0u);
  EXPECT_EQ(scratch.neighbourhood.agents.size(), 1u);  // only agent 1 is within 3 m of (4, 0)
}

TEST(HrvoDecision, AnotherPreferredVelocityInTheViewIsTheCounterfactual) {
  // decide() reads the preferred velocity from the view: giving agent j another one there is
  // the same as asking decideForGoals for the goal it points to.
  const Crowd crowd = randomCrowd(40, 4.0, 71);
  const GoalDirectedWorld owned(crowd.agents, crowd.walls, kDt);
  const std::size_t j = 9;
  const Vec2 goal{-12.0, 7.0};
  std::vector<Vec2> preferred(owned.view().preferred_velocities.begin(), owned.view().preferred_velocities.end());
  preferred[j] = preferredVelocity(crowd.agents[j].position, goal, crowd.agents[j].params.preferred_speed_mps, kDt);
  WorldView changed = owned.view();
  changed.preferred_velocities = preferred;
  DecisionScratch scratch;
  std::vector<Decision> out(1);
  decideForGoals(owned.view(), j, std::vector<Vec2>{goal}, out, scratch);
  EXPECT_EQ(decide(changed, j, scratch).velocity, out[0].velocity);
  EXPECT_NE(decide(owned.view(), j, scratch).velocity, out[0].velocity);
}

}  // namespace
}  // namespace intent::motion
