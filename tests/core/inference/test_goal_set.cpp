#include "inference/goal_set.h"

#include <gtest/gtest.h>

#include "inference/goal_discovery.h"

#include <random>

namespace intent::inference {
namespace {

TEST(GoalGrid, ThePapersHundredGoalsOneByHalfAMetre) {
  const auto goals = sampledGoalGrid({{0.0, 0.0}, {9.0, 4.5}});
  ASSERT_EQ(goals.size(), 100u);
  EXPECT_EQ(goals.front().position, (Vec2{0.0, 0.0}));
  EXPECT_EQ(goals.back().position, (Vec2{9.0, 4.5}));
  EXPECT_DOUBLE_EQ(goals[1].position.x - goals[0].position.x, 1.0);
  EXPECT_DOUBLE_EQ(goals[10].position.y - goals[0].position.y, 0.5);
  EXPECT_NO_THROW(validateGoals(goals));
}

TEST(GoalGrid, RejectsNonsense) {
  EXPECT_THROW(sampledGoalGrid({{0, 0}, {1, 1}}, {0.0, 0.5, 0.25}), std::invalid_argument);
  EXPECT_THROW(sampledGoalGrid({{2, 0}, {1, 1}}), std::invalid_argument);
}

TEST(ValidateGoals, NamesTheBadGoal) {
  std::vector<Goal> goals{{1, "door", {0, 0}, 1.0}, {1, "lift", {5, 0}, 1.0}};
  try {
    validateGoals(goals);
    FAIL() << "duplicate id accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lift"), std::string::npos) << e.what();
  }
  goals[1].id = 2;
  goals[1].radius_m = 0.0;
  EXPECT_THROW(validateGoals(goals), std::invalid_argument);
}

TEST(GoalDiscovery, FindsTheClustersWhereTracksEndAndIgnoresStrays) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 0.4);
  const Vec2 exits[3] = {{-10, 0}, {10, 2}, {0, 12}};
  std::vector<Vec2> endpoints;
  for (int i = 0; i < 60; ++i) {
    const Vec2 e = exits[i % 3];
    endpoints.push_back({e.x + noise(rng), e.y + noise(rng)});
  }
  endpoints.push_back({30, 30});  // a stray end
  const auto goals = discoverGoals(endpoints);
  ASSERT_EQ(goals.size(), 3u);
  for (const Vec2& e : exits) {
    double nearest = 1e9;
    for (const auto& g : goals) nearest = std::min(nearest, norm(g.position - e));
    EXPECT_LT(nearest, 0.3);
  }
  for (const auto& g : goals) EXPECT_GE(g.radius_m, 1.0);
  EXPECT_EQ(discoverGoals(endpoints)[0].position, goals[0].position);  // deterministic
}

}  // namespace
}  // namespace intent::inference
