#include "eval/goal_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace intent::eval {
namespace {

// People walking straight from the middle to one of four exits, 2.5 samples a second.
std::vector<TrajectorySample> straightWalkers(const std::vector<inference::Goal>& goals) {
  std::vector<TrajectorySample> samples;
  for (std::uint64_t id = 0; id < 12; ++id) {
    const Vec2 start{0.3 * static_cast<double>(id % 3), -0.2 * static_cast<double>(id % 2)};
    const Vec2 goal = goals[id % goals.size()].position;
    const Vec2 step = normalized(goal - start) * (1.3 * 0.4);
    const int first_frame = 5 * static_cast<int>(id);  // everyone on one 0.4 s frame clock
    for (int k = 0; k < 20; ++k) samples.push_back({0.4 * (first_frame + k), id, start + step * k});
  }
  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id); });
  return samples;
}

TEST(GoalEvaluation, StraightWalkersAreReadByEveryMethodLateInTheirWalk) {
  const std::vector<inference::Goal> goals{
      {0, "e", {12, 0}, 1}, {1, "w", {-12, 0}, 1}, {2, "n", {0, 12}, 1}, {3, "s", {0, -12}, 1}};
  const auto samples = straightWalkers(goals);
  const SceneResult r = evaluateGoals(samples, goals, allIds(samples), standardMethods());
  EXPECT_EQ(r.trajectories, 12u);
  EXPECT_EQ(r.skipped_far_from_goal, 0u);
  EXPECT_EQ(r.methods.size(), 4u);  // counterfactual, constant_velocity, plain_bayes, paper
  for (const auto& [name, scores] : r.methods) {
    ASSERT_EQ(scores.at.size(), 4u) << name;
    const FractionScores& late = scores.at[3];
    EXPECT_EQ(late.count, 12u) << name;
    EXPECT_DOUBLE_EQ(late.mean(late.top1), 1.0) << name;
    EXPECT_GT(late.mean(late.p_true), 0.9) << name;
    EXPECT_LT(late.mean(late.nll), -std::log(0.9)) << name;
  }
}

// Two people walking head on along the same line, and one far off to the side walking parallel.
TEST(GoalEvaluation, OnlyPeopleOnACollisionCourseAreInteracting) {
  const std::vector<inference::Goal> goals{{0, "e", {12, 0}, 1}, {1, "w", {-12, 0}, 1}};
  std::vector<TrajectorySample> samples;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.4 * k, d = 1.3 * t;
    samples.push_back({t, 1, {-10 + d, 0.0}});
    samples.push_back({t, 2, {10 - d, 0.2}});
    samples.push_back({t, 3, {-10 + d, 30.0}});
  }
  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id); });
  GoalEvalParams params;
  params.max_goal_distance_m = 100.0;
  const SceneResult r = evaluateGoals(samples, goals, allIds(samples), standardMethods(), params);
  ASSERT_EQ(r.trajectories, 3u);
  // 20 m apart closing at 2.6 m/s: the closest approach within 4 s is under 1 m from t = 3.6 s
  // (sample 9 of 20: the 0.5 checkpoint) on; the parallel walker 30 m away never is.
  EXPECT_EQ(r.interacting, (std::vector<std::size_t>{0, 2, 2, 2}));
  EXPECT_EQ(r.interacting_methods.at("counterfactual").at[1].count, 2u);
  EXPECT_EQ(r.methods.at("counterfactual").at[1].count, 3u);
}

TEST(GoalEvaluation, TrajectoriesEndingFarFromEveryGoalAreSkippedAndCounted) {
  const std::vector<inference::Goal> goals{{0, "far", {100, 100}, 1}};
  const std::vector<inference::Goal> walk_goals{{0, "e", {12, 0}, 1}};
  const auto samples = straightWalkers(walk_goals);
  const SceneResult r = evaluateGoals(samples, goals, allIds(samples), standardMethods());
  EXPECT_EQ(r.trajectories, 0u);
  EXPECT_EQ(r.skipped_far_from_goal, 12u);
}

TEST(GoalEvaluation, DiscoverySplitsTrajectoriesIntoDisjointHalves) {
  const std::vector<inference::Goal> goals{{0, "e", {12, 0}, 1}, {1, "w", {-12, 0}, 1}};
  const auto samples = straightWalkers(goals);
  const DiscoverySplit split = splitForDiscovery(samples);
  EXPECT_EQ(split.endpoints.size(), 12u);  // 6 discovery trajectories, 2 endpoints each
  EXPECT_EQ(split.evaluate.size(), 6u);
  EXPECT_EQ(split.evaluate.front(), 6u);
}

}  // namespace
}  // namespace intent::eval
