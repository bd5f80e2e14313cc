#include "eval/goal_evaluation.h"

#include <gtest/gtest.h>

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
  std::sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) {
    return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id);
  });
  return samples;
}

TEST(GoalEvaluation, StraightWalkersAreReadByEveryMethodLateInTheirWalk) {
  const std::vector<inference::Goal> goals{{0, "e", {12, 0}, 1}, {1, "w", {-12, 0}, 1},
                                           {2, "n", {0, 12}, 1}, {3, "s", {0, -12}, 1}};
  const auto samples = straightWalkers(goals);
  const SceneResult r = evaluateGoals(samples, goals, allIds(samples), standardMethods());
  EXPECT_EQ(r.trajectories, 12u);
  EXPECT_EQ(r.skipped_far_from_goal, 0u);
  for (const auto& [name, scores] : r.methods) {
    ASSERT_EQ(scores.top1.size(), 4u) << name;
    EXPECT_DOUBLE_EQ(scores.top1[3], 1.0) << name;
    EXPECT_GT(scores.p_true[3], 0.9) << name;
  }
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
