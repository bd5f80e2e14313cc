// Goal priors from a site's history (goal_prior.h) and how GoalInference starts from them.
#include "inference/goal_prior.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "inference/goal_inference.h"

namespace intent::inference {
namespace {

const std::vector<Goal> kGoals{{0, "west", {-10, 0}, 1}, {1, "east", {10, 0}, 1}, {2, "north", {0, 10}, 1}};

TEST(GoalPrior, CountsWhereEarlierTracksEndedWithOneForEveryGoal) {
  const std::vector<Vec2> ends{{9, 0}, {11, 1}, {-10, 0}, {0, 40}};  // the last is 30 m from every goal
  EXPECT_EQ(goalPriorFromEnds(kGoals, ends, 6.0), (std::vector<double>{2, 3, 1}));
  EXPECT_THROW(goalPriorFromEnds({}, ends, 6.0), std::invalid_argument);
  EXPECT_THROW(goalPriorFromEnds(kGoals, ends, 0.0), std::invalid_argument);
}

TEST(GoalPrior, TransitionsCountFromWhereATrackStartedToWhereItEnded) {
  const std::vector<Vec2> starts{{-10, 0}, {-9, 1}, {10, 0}, {0, 40}};
  const std::vector<Vec2> ends{{10, 0}, {10, 1}, {0, 10}, {10, 0}};
  const auto rows = goalTransitions(kGoals, starts, ends, 6.0);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<double>{1, 3, 1}));  // west -> east twice
  EXPECT_EQ(rows[1], (std::vector<double>{1, 1, 2}));  // east -> north once
  EXPECT_EQ(rows[2], (std::vector<double>{1, 1, 1}));  // the stray start counts nowhere
  EXPECT_THROW(goalTransitions(kGoals, starts, {}, 6.0), std::invalid_argument);
}

TEST(GoalPrior, AnAgentStartsFromTheRowOfTheGoalItAppearsAtAndFromTheMarginalElsewhere) {
  InferenceParams params;
  params.initial_prior = {1, 1, 2};
  params.prior_from_goal = {{0, 3, 1}, {1, 1, 2}, {1, 1, 1}};
  params.prior_from_goal_distance_m = 3.0;
  GoalInference inference(kGoals, params);
  inference.update(0.0, std::vector<ObservedAgent>{{1, {-9, 0}, {1, 0}}, {2, {0, -20}, {0, 1}}});
  const auto& at_west = inference.belief(1)->posterior;
  EXPECT_NEAR(at_west[1], 0.75, 1e-12);
  EXPECT_NEAR(at_west[2], 0.25, 1e-12);
  EXPECT_GT(at_west[0], 0.0);                                  // a zero weight is held at the floor, not 0
  EXPECT_NEAR(inference.belief(2)->posterior[2], 0.5, 1e-12);  // 20 m from every goal: initial_prior
  params.prior_from_goal = {{1, 1, 1}};
  EXPECT_THROW(GoalInference(kGoals, params), std::invalid_argument);  // one row per goal
  params.prior_from_goal = {{1, 1, 1}, {1, 1}, {1, 1, 1}};
  EXPECT_THROW(GoalInference(kGoals, params), std::invalid_argument);
}

TEST(GoalPrior, LeavingAReachedGoalStartsFromThatGoalsRow) {
  InferenceParams params;
  params.goal_switch_rate_per_s = 0.0;
  params.prior_from_goal = {{1, 1, 1}, {1, 1, 1}, {0, 0, 1}};  // who leaves north goes north (only)
  params.prior_from_goal_distance_m = 1.0;
  GoalInference inference(kGoals, params);
  // Walk north from the origin into north's radius and out again beyond it.
  double t = 0.0;
  for (double y = 5.0; y <= 12.0; y += 0.5, t += 0.4)
    inference.update(t, std::vector<ObservedAgent>{{7, {0, y}, {0, 1.25}}});
  EXPECT_NEAR(inference.belief(7)->posterior[2], 1.0, 1e-9);
}

}  // namespace
}  // namespace intent::inference
