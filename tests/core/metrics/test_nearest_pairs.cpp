// The demo's live accuracy: greedy nearest pairs within a gate, and the goal hits among them.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "metrics/nearest_pairs.h"

namespace intent::metrics {
namespace {

TEST(GreedyNearestPairs, TakesTheClosestPairFirstEvenWhenATotalWouldBeSmaller) {
  // Truth 0 at 0 and truth 1 at 1.0; agents at 0.5 and -0.6 (gate 0.75). Agent 0 is 0.5 m from
  // both: the tie goes to truth 0, and truth 1 then has no agent in the gate. The minimum total
  // (truth 0 -> agent 1, truth 1 -> agent 0) would pair both.
  const std::vector<Vec2> truth{{0.0, 0.0}, {1.0, 0.0}};
  const std::vector<Vec2> agents{{0.5, 0.0}, {-0.6, 0.0}};
  const auto pairs = greedyNearestPairs(truth, agents);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].truth, 0u);
  EXPECT_EQ(pairs[0].hypothesis, 0u);
  EXPECT_DOUBLE_EQ(pairs[0].distance_sq_m2, 0.25);
}

TEST(GreedyNearestPairs, EachOnceClosestFirstAndNeverBeyondTheGate) {
  const std::vector<Vec2> truth{{0.0, 0.0}, {5.0, 0.0}, {10.0, 0.0}};
  const std::vector<Vec2> agents{{5.1, 0.0}, {0.3, 0.0}, {0.2, 0.0}, {10.0, 0.76}};
  const auto pairs = greedyNearestPairs(truth, agents);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].truth, 1u);  // 0.1 m
  EXPECT_EQ(pairs[0].hypothesis, 0u);
  EXPECT_EQ(pairs[1].truth, 0u);  // 0.2 m, not the agent at 0.3
  EXPECT_EQ(pairs[1].hypothesis, 2u);
  // The agent 0.76 m from truth 2 is outside the default 0.75 m gate; a wider one pairs it.
  EXPECT_EQ(greedyNearestPairs(truth, agents, {0.8}).size(), 3u);
}

TEST(GreedyNearestPairs, RefusesAGateThatIsNotPositive) {
  const std::vector<Vec2> one{{0.0, 0.0}};
  EXPECT_THROW(greedyNearestPairs(one, one, {0.0}), std::invalid_argument);
  EXPECT_THROW(greedyNearestPairs(one, one, {-1.0}), std::invalid_argument);
  EXPECT_THROW(greedyNearestPairs(one, one, {std::nan("")}), std::invalid_argument);
  EXPECT_THROW(greedyNearestPairs(one, one, {INFINITY}), std::invalid_argument);
}

TEST(MeasureGoalAccuracy, CountsPairsErrorsAndGoalHits) {
  const std::vector<GoalLabelledPoint> truth{{{0.0, 0.0}, 1}, {{3.0, 0.0}, 2}, {{9.0, 0.0}, 1}};
  const std::vector<GoalLabelledPoint> agents{{{0.0, 0.3}, 1}, {{3.4, 0.0}, 1}};
  const InstantGoalAccuracy acc = measureGoalAccuracy(truth, agents);
  EXPECT_EQ(acc.truth, 3u);
  EXPECT_EQ(acc.matched, 2u);
  EXPECT_EQ(acc.goal_hits, 1u);
  EXPECT_NEAR(acc.mean_position_error_m, 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(acc.goal_accuracy, 0.5);
}

TEST(MeasureGoalAccuracy, NothingPairedIsZeroNotNaN) {
  const InstantGoalAccuracy none = measureGoalAccuracy({{{0.0, 0.0}, 1}}, {});
  EXPECT_EQ(none.truth, 1u);
  EXPECT_EQ(none.matched, 0u);
  EXPECT_EQ(none.mean_position_error_m, 0.0);
  EXPECT_EQ(none.goal_accuracy, 0.0);
}

}  // namespace
}  // namespace intent::metrics
