#include "inference/goal_inference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "inference/prediction.h"
#include "motion/hrvo_simulator.h"

namespace intent::inference {
namespace {

std::vector<Goal> goalsAt(std::initializer_list<Vec2> positions, double radius = 0.5) {
  std::vector<Goal> goals;
  for (const Vec2& p : positions) goals.push_back({static_cast<int>(goals.size()), "", p, radius});
  return goals;
}

std::vector<ObservedAgent> observe(const motion::HrvoSimulator& sim) {
  std::vector<ObservedAgent> out;
  for (std::size_t i = 0; i < sim.agentCount(); ++i) out.push_back({i, sim.agent(i).position, sim.agent(i).velocity});
  return out;
}

// Simulated people with the parameters the inference assumes for a new track.
motion::AgentParams personParams(const InferenceParams& ip) {
  motion::AgentParams p = ip.agent;
  p.preferred_speed_mps = ip.fit.default_preferred_speed_mps;
  p.max_speed_mps = ip.fit.default_max_speed_mps;
  p.max_acceleration_mps2 = ip.fit.default_max_acceleration_mps2;
  return p;
}

double angleBetween(Vec2 a, Vec2 b) { return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0)); }

TEST(GoalInference, ThePapersFaceToFaceExample) {
  // Agents 1 and 2 walk between goals 1 and 2, head on, 3 m apart. To evade, agent 1 veers so
  // far that its velocity points more toward goal 3 than toward goal 2. Counterfactual reasoning
  // knows that veering is what someone heading to goal 2 does here; a constant-velocity model
  // does not.
  InferenceParams params;
  params.agent.radius_m = 0.4;
  const Vec2 g1{-8, 0}, g2{8, 0}, g3{8, -3.5};
  const auto goals = goalsAt({g1, g2, g3});
  motion::HrvoSimulator sim({0.1});
  const motion::AgentParams p = personParams(params);
  sim.addAgent({{-1.5, 0.0}, {1.3, 0.0}, g2, p});
  sim.addAgent({{1.5, 0.0}, {-1.3, 0.0}, g1, p});

  int tested = 0;
  for (int step = 0; step < 30; ++step) {
    const auto before = observe(sim);
    sim.step();
    const auto after = observe(sim);
    const Vec2 v = after[0].velocity;
    const Vec2 from = before[0].position;
    if (angleBetween(v, g3 - from) >= angleBetween(v, g2 - from)) continue;
    ++tested;  // this step's velocity points more toward goal 3

    InferenceParams cv = params;
    cv.model = VelocityModel::kConstantVelocity;
    GoalInference counterfactual(goals, params), constant_velocity(goals, cv);
    for (GoalInference* inf : {&counterfactual, &constant_velocity}) {
      inf->update(0.0, before);
      inf->update(0.1, after);
    }
    EXPECT_EQ(counterfactual.belief(0)->most_likely, 1u) << "step " << step;
    EXPECT_EQ(constant_velocity.belief(0)->most_likely, 2u) << "step " << step;
  }
  EXPECT_GT(tested, 0) << "agent 1 never veered toward goal 3: the scene does not test anything";
}

TEST(GoalInference, AnUnobstructedAgentLeavingAGoalIsReadAfterOneUpdateAt10Hz) {
  const InferenceParams params;
  const auto goals = goalsAt({{0, 0}, {8, 0}, {0, 8}, {-8, 0}, {0, -8}, {6, 6}});
  for (std::size_t target = 1; target < goals.size(); ++target) {
    motion::HrvoSimulator sim({0.1});
    sim.addAgent({{0, 0}, {}, goals[target].position, personParams(params)});
    GoalInference inference(goals, params);
    inference.update(0.0, observe(sim));
    sim.step();
    inference.update(0.1, observe(sim));
    const AgentBelief* b = inference.belief(0);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(b->most_likely, target);
    EXPECT_EQ(b->updates, 1u);
  }
}

// Walks toward goal 0 for 60 s, then turns to goal 1; returns the posterior of goal 1 at the
// turn and over the 5 s after it (10 Hz).
std::vector<double> changeOfMind(double switch_rate_per_s) {
  InferenceParams params;
  params.goal_switch_rate_per_s = switch_rate_per_s;
  const auto goals = goalsAt({{120, 0}, {75, 15}, {-10, 10}});
  GoalInference inference(goals, params);
  motion::HrvoSimulator sim({0.1});
  sim.addAgent({{0, 0}, {1.3, 0}, goals[0].position, personParams(params)});
  double t = 0.0;
  inference.update(t, observe(sim));
  for (int s = 0; s < 600; ++s) {
    sim.step();
    inference.update(t += 0.1, observe(sim));
  }
  EXPECT_GT(inference.belief(0)->posterior[0], 0.99);
  std::vector<double> after{inference.belief(0)->posterior[1]};
  sim.setGoal(0, goals[1].position);
  for (int s = 0; s < 50; ++s) {
    sim.step();
    inference.update(t += 0.1, observe(sim));
    const auto& post = inference.belief(0)->posterior;
    EXPECT_NEAR(std::accumulate(post.begin(), post.end(), 0.0), 1.0, 1e-12);
    for (double p : post) EXPECT_GT(p, 0.0);
    after.push_back(post[1]);
  }
  return after;
}

TEST(GoalInference, APersonWhoChangesTheirMindIsFollowedWithGoalSwitching) {
  const auto after = changeOfMind(0.1);
  std::size_t first = after.size();
  for (std::size_t i = 1; i < after.size(); ++i)
    if (after[i] > 0.5) {
      first = i;
      break;
    }
  EXPECT_LE(first, 30u) << "not followed within 3 s";
  EXPECT_GT(after.back(), 0.9);
}

TEST(GoalInference, ThePlainRecursionCannotFollowAChangeOfMind) {
  // With eps = 0, a minute of evidence for goal 0 push goal 1 down to the floor, 700
  // nats behind (where the paper's linear-space recursion would hold exactly 0 forever). One
  // update regains at most |v_g0 - v_g1|^2 / (2 sigma^2) <= (2 a dt)^2 / (2 * 0.1^2) = 32 nats
  // (a = 4 m/s^2, dt = 0.1 s, sigma >= 0.1 m/s), so catching up takes at least 22 updates:
  // nothing in the next two seconds can do it, whatever the person does. With goal switching
  // the same person is followed within a second or two (the test above).
  const auto after = changeOfMind(0.0);
  EXPECT_LT(after.front(), 1e-250);
  for (std::size_t i = 1; i <= 20; ++i) EXPECT_LT(after[i], 0.5) << i;
}

TEST(GoalInference, ThousandGoalsThousandAgentsStayFiniteAndNormalised) {
  const auto goals = sampledGoalGrid({{-50, -25}, {49, 24.5}}, {1.0, 5.0, 0.25});
  ASSERT_EQ(goals.size(), 1000u);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-60, 60), vel(-1.5, 1.5);
  std::vector<ObservedAgent> agents;
  for (std::uint64_t i = 0; i < 1000; ++i) agents.push_back({i, {pos(rng), pos(rng)}, {vel(rng), vel(rng)}});
  GoalInference inference(goals, {});
  inference.update(0.0, agents);
  for (auto& a : agents) a.position += a.velocity * 0.1;
  inference.update(0.1, agents);
  for (const AgentBelief& b : inference.beliefs()) {
    double sum = 0.0;
    for (double p : b.posterior) {
      ASSERT_TRUE(std::isfinite(p));
      ASSERT_GT(p, 0.0);
      sum += p;
    }
    ASSERT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(GoalInference, SharedNeighbourhoodEqualsCopyingTheSimulationPerGoal) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> pos(-6, 6), vel(-1.2, 1.2);
  const auto goals = goalsAt({{-8, -8}, {8, -8}, {8, 8}, {-8, 8}, {0, 9}});
  InferenceParams fast_params;
  InferenceParams naive_params;
  naive_params.method = CounterfactualMethod::kCopySimulation;
  GoalInference fast(goals, fast_params), naive(goals, naive_params);
  std::vector<ObservedAgent> agents;
  for (std::uint64_t i = 0; i < 20; ++i) agents.push_back({i, {pos(rng), pos(rng)}, {vel(rng), vel(rng)}});
  for (int s = 0; s < 6; ++s) {
    fast.update(0.1 * s, agents);
    naive.update(0.1 * s, agents);
    for (const AgentBelief& b : fast.beliefs()) {
      const AgentBelief* n = naive.belief(b.id);
      ASSERT_EQ(b.expected_velocities.size(), n->expected_velocities.size());
      for (std::size_t g = 0; g < b.expected_velocities.size(); ++g) {
        EXPECT_NEAR(b.expected_velocities[g].x, n->expected_velocities[g].x, 1e-9);
        EXPECT_NEAR(b.expected_velocities[g].y, n->expected_velocities[g].y, 1e-9);
      }
      for (std::size_t g = 0; g < goals.size(); ++g) EXPECT_NEAR(b.posterior[g], n->posterior[g], 1e-9);
    }
    for (auto& a : agents) {
      a.velocity = a.velocity + Vec2{vel(rng), vel(rng)} * 0.1;
      a.position += a.velocity * 0.1;
    }
  }
}

TEST(GoalInference, LeavingAReachedGoalStartsThePosteriorOverReachingItDoesNot) {
  const auto goals = goalsAt({{3, 0}, {-10, 0}, {0, 10}}, 1.0);
  GoalInference inference(goals, {});
  std::vector<ObservedAgent> a{{7, {0, 0}, {1.3, 0}}};
  double t = 0;
  inference.update(t, a);
  int updates = 0;
  while (norm(a[0].position - goals[0].position) > goals[0].radius_m) {
    a[0].position.x += 0.13;
    inference.update(t += 0.1, a);
    ++updates;
  }
  // Arrived: the belief still names the goal reached (it used to start over here, so that
  // a person arriving at their goal was scored against a uniform posterior).
  EXPECT_GT(updates, 10);
  EXPECT_EQ(inference.belief(7)->updates, static_cast<std::size_t>(updates));
  EXPECT_GT(inference.belief(7)->posterior[0], 0.9);
  // Through the goal and out the other side: heading somewhere new, start over.
  while (norm(a[0].position - goals[0].position) <= goals[0].radius_m) {
    a[0].position.x += 0.13;
    inference.update(t += 0.1, a);
  }
  EXPECT_EQ(inference.belief(7)->updates, 0u);
  EXPECT_NEAR(inference.belief(7)->posterior[1], 1.0 / 3.0, 1e-12);
}

TEST(GoalInference, StartingInsideAGoalIsNotReachingIt) {
  const auto goals = goalsAt({{0, 0}, {10, 0}, {-10, 0}}, 1.0);
  GoalInference inference(goals, {});
  std::vector<ObservedAgent> a{{7, {0, 0}, {1.3, 0}}};
  double t = 0;
  inference.update(t, a);
  for (int i = 0; i < 20; ++i) {
    a[0].position.x += 0.13;
    inference.update(t += 0.1, a);
  }
  // Left the start goal after 8 updates: the evidence gathered inside it is kept.
  EXPECT_EQ(inference.belief(7)->updates, 20u);
  EXPECT_GT(inference.belief(7)->posterior[1], 0.9);
}

TEST(GoalInference, BadInputIsRejectedAndLosesNothing) {
  GoalInference inference(goalsAt({{5, 0}, {-5, 0}}), {});
  const std::vector<ObservedAgent> ok{{1, {0, 0}, {1, 0}}};
  inference.update(1.0, ok);
  EXPECT_THROW(inference.update(1.0, ok), std::invalid_argument);  // stamp does not advance
  const std::vector<ObservedAgent> twice{{1, {0, 0}, {1, 0}}, {1, {1, 0}, {1, 0}}};
  EXPECT_THROW(inference.update(2.0, twice), std::invalid_argument);
  const std::vector<ObservedAgent> nan{{1, {NAN, 0}, {1, 0}}};
  EXPECT_THROW(inference.update(2.0, nan), std::invalid_argument);
  EXPECT_NE(inference.belief(1), nullptr);
  EXPECT_DOUBLE_EQ(inference.lastStamp(), 1.0);
  EXPECT_NO_THROW(inference.update(1.1, ok));
  EXPECT_EQ(inference.belief(1)->updates, 1u);
  EXPECT_THROW(GoalInference({}, {}), std::invalid_argument);
}

TEST(GoalInference, AShortAbsenceKeepsTheBeliefALongOneForgetsIt) {
  GoalInference inference(goalsAt({{10, 0}, {-10, 0}}), {});
  std::vector<ObservedAgent> walker{{1, {0, 0}, {1.3, 0}}};
  const std::vector<ObservedAgent> other{{2, {0, 9}, {0, 0}}};
  double t = 0;
  for (int s = 0; s < 10; ++s, walker[0].position.x += 0.13) inference.update(t += 0.1, walker);
  const double before = inference.belief(1)->posterior[0];
  EXPECT_GT(before, 0.9);
  inference.update(t += 0.5, other);  // the walker is missed for a moment
  EXPECT_EQ(inference.belief(1), nullptr);
  inference.update(t += 0.1, walker);
  EXPECT_DOUBLE_EQ(inference.belief(1)->posterior[0], before);  // kept, re-anchored
  inference.update(t += 3.0, other);
  inference.update(t += 0.1, walker);
  EXPECT_DOUBLE_EQ(inference.belief(1)->posterior[0], 0.5);  // gone too long: starts over
}

TEST(GoalInference, NewAgentsStartFromAConfiguredPrior) {
  InferenceParams params;
  params.initial_prior = {3.0, 1.0, 0.0};
  GoalInference inference(goalsAt({{10, 0}, {-10, 0}, {0, 10}}), params);
  inference.update(0.0, std::vector<ObservedAgent>{{4, {0, 0}, {0, 0}}});
  const auto& p = inference.belief(4)->posterior;
  EXPECT_NEAR(p[0], 0.75, 1e-12);
  EXPECT_NEAR(p[1], 0.25, 1e-12);
  EXPECT_GT(p[2], 0.0);  // held at the floor, not 0
  params.initial_prior = {1.0, 1.0};
  EXPECT_THROW(GoalInference(goalsAt({{10, 0}, {-10, 0}, {0, 10}}), params), std::invalid_argument);
  params.initial_prior = {0.0, 0.0, 0.0};
  EXPECT_THROW(GoalInference(goalsAt({{10, 0}, {-10, 0}, {0, 10}}), params), std::invalid_argument);
}

TEST(Prediction, RollsEveryoneTowardTheirMostLikelyGoal) {
  const auto goals = goalsAt({{10, 0}, {-10, 0}});
  GoalInference inference(goals, {});
  std::vector<ObservedAgent> a{{1, {0, 0.5}, {1.3, 0}}, {2, {0, -0.5}, {-1.3, 0}}};
  inference.update(0.0, a);
  for (auto& x : a) x.position += x.velocity * 0.1;
  inference.update(0.1, a);
  const auto paths = predictPaths(inference, {2.0, 0.2});
  ASSERT_EQ(paths.size(), 2u);
  ASSERT_EQ(paths[0].positions.size(), 10u);
  EXPECT_GT(paths[0].positions.back().x, a[0].position.x + 1.5);
  EXPECT_LT(paths[1].positions.back().x, a[1].position.x - 1.5);
  EXPECT_THROW(predictPaths(inference, {1.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::inference

namespace intent::inference {
namespace {

// The walker's counterfactual velocities with `others` around, against deciding alone.
std::vector<Vec2> expectedWith(const InferenceParams& params, const std::vector<ObservedAgent>& others) {
  const auto goals = goalsAt({{10, 0}, {0, 10}, {-10, 0}}, 1.0);
  GoalInference inference(goals, params);
  std::vector<ObservedAgent> a{{1, {0, 0}, {1.2, 0.3}}};
  a.insert(a.end(), others.begin(), others.end());
  inference.update(0.0, a);
  for (auto& x : a) x.position += x.velocity * 0.4;
  inference.update(0.4, a);
  return inference.belief(1)->expected_velocities;
}

TEST(GoalInference, ACompanionAndANeighbourBeyondTheHorizonAreNoObstacles) {
  InferenceParams rules;
  rules.companion_distance_m = 1.5;
  rules.obstacle_horizon_s = 1.0;
  const std::vector<Vec2> alone = expectedWith(rules, {});
  // Walking alongside at nearly the same velocity, 0.75 m to the left and a little behind.
  const std::vector<ObservedAgent> companion{{2, {-0.3, 0.7}, {1.2, 0.4}}};
  // Head on, 4.5 m ahead at the second update (inside the 5 m neighbourhood): 1 s at (top
  // speed <= 2) + 1.3 m/s closes at most 3.3 m of the 4.0 m gap.
  const std::vector<ObservedAgent> far{{3, {5.5, 0.3}, {-1.3, 0.0}}};
  EXPECT_EQ(expectedWith(rules, companion), alone);
  EXPECT_EQ(expectedWith(rules, far), alone);
  // Without the rules the companion is an obstacle of the paper's HRVO (to turning north).
  const InferenceParams paper;
  EXPECT_NE(expectedWith(paper, companion), expectedWith(paper, {}));
}

TEST(ConeHorizon, TimeToContact) {
  // Head on, closing at 2 m/s, 5 m apart, touching at 1 m: 2 s.
  EXPECT_DOUBLE_EQ(timeToContact({0, 0}, {1, 0}, {5, 0}, {-1, 0}, 1.0), 2.0);
  EXPECT_EQ(timeToContact({0, 0}, {1, 0}, {0.5, 0}, {1, 0}, 1.0), 0.0);          // already touching
  EXPECT_TRUE(std::isinf(timeToContact({0, 0}, {1, 0}, {5, 0}, {1, 0}, 1.0)));   // same velocity
  EXPECT_TRUE(std::isinf(timeToContact({0, 0}, {-1, 0}, {5, 0}, {0, 0}, 1.0)));  // walking away
  EXPECT_TRUE(std::isinf(timeToContact({0, 0}, {1, 0}, {5, 2}, {0, 0}, 1.0)));   // passes 2 m by
}

TEST(GoalInference, AConeBeyondItsHorizonIsNoObstacleForThatGoalOnly) {
  // Head on, 3.5 m ahead on the walk east: touching (0.5 m) after about 3 m / 2.6 m/s = 1.2 s.
  // The walk north never comes near it.
  const std::vector<ObservedAgent> ahead{{2, {3.5, 0.0}, {-1.3, 0.0}}};
  const std::size_t east = 0, north = 1;
  InferenceParams one_second;
  one_second.cone_horizon_s = 1.0;
  InferenceParams three_seconds;
  three_seconds.cone_horizon_s = 3.0;
  const std::vector<Vec2> alone = expectedWith(InferenceParams{}, {});
  // Within 1 s of nobody: the walker's answers are bitwise those of walking alone.
  EXPECT_EQ(expectedWith(one_second, ahead), alone);
  // Within 3 s of it on the walk east only: east turns aside, north is the lone walk.
  const std::vector<Vec2> three = expectedWith(three_seconds, ahead);
  EXPECT_GT(norm(three[east] - alone[east]), 0.02);  // reciprocal: it takes half the evasion
  EXPECT_EQ(three[north], alone[north]);
  // And the full-cone HRVO avoids it toward east as the 3 s horizon does.
  EXPECT_EQ(expectedWith(InferenceParams{}, ahead)[east], three[east]);
  InferenceParams bad;
  bad.cone_horizon_s = -1.0;
  EXPECT_THROW(GoalInference(goalsAt({{1, 0}}), bad), std::invalid_argument);
}

}  // namespace
}  // namespace intent::inference
