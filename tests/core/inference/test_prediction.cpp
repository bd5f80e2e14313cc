// The served path model (PathModel::kPosteriorHeading) against the rollout it replaced, and the
// inference stage intentd and intent-eval paths share.
#include "inference/prediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "inference/inference_stage.h"

namespace intent::inference {
namespace {

std::vector<Goal> goalsAt(std::initializer_list<Vec2> positions) {
  std::vector<Goal> goals;
  for (const Vec2& p : positions) goals.push_back({static_cast<int>(goals.size()), "g", p, 0.5});
  return goals;
}

// One walker at the origin seen twice 0.1 s apart with velocity v (no goal switching, so the
// posterior is the prior's and the likelihood's alone).
GoalInference walker(const std::vector<Goal>& goals, Vec2 v) {
  InferenceParams params;
  params.goal_switch_rate_per_s = 0.0;
  GoalInference inference(goals, params);
  inference.update(0.0, std::vector<ObservedAgent>{{1, v * -0.1, v}});
  inference.update(0.1, std::vector<ObservedAgent>{{1, {0, 0}, v}});
  return inference;
}

PredictionParams oldRollout() {
  PredictionParams p;
  p.model = PathModel::kMostLikelyGoal;
  return p;
}

TEST(Prediction, TheServedPathTurnsGraduallyFromTheObservedHeading) {
  const auto inference = walker(goalsAt({{0, 20}}), {1.3, 0});
  const auto served = predictPaths(inference, {4.0, 0.2});
  const auto old = predictPaths(inference, oldRollout());
  ASSERT_EQ(served[0].positions.size(), 20u);
  // The first step goes the way the person walks; the old rollout turned at once.
  EXPECT_NEAR(served[0].positions[0].x, 1.3 * 0.2, 1e-6);
  EXPECT_NEAR(served[0].positions[0].y, 0.0, 1e-6);
  EXPECT_GT(old[0].positions[0].y, 0.1);  // as fast as the acceleration limit allows
  // Then it bends toward the goal: every step's heading points further up than the last.
  double last_angle = -1.0;
  for (std::size_t k = 1; k < served[0].positions.size(); ++k) {
    const Vec2 d = served[0].positions[k] - served[0].positions[k - 1];
    const double angle = std::atan2(d.y, d.x);
    EXPECT_GT(angle, last_angle) << k;
    last_angle = angle;
  }
  EXPECT_GT(last_angle, 0.5);
}

TEST(Prediction, AFlatPosteriorKeepsTheObservedHeading) {
  // Goals left and right of a person walking straight between them: the directions cancel.
  const auto inference = walker(goalsAt({{0, 10}, {0, -10}}), {1.3, 0});
  ASSERT_NEAR(inference.belief(1)->posterior[0], 0.5, 1e-9);
  const auto served = predictPaths(inference, {4.0, 0.2});
  for (std::size_t k = 0; k < served[0].positions.size(); ++k) {
    EXPECT_NEAR(served[0].positions[k].y, 0.0, 1e-9) << k;
    EXPECT_NEAR(served[0].positions[k].x, 1.3 * 0.2 * static_cast<double>(k + 1), 1e-6) << k;
  }
  // The old rollout walks off toward one of them.
  EXPECT_GT(std::abs(predictPaths(inference, oldRollout())[0].positions.back().y), 3.0);
}

TEST(Prediction, TheServedPathWalksOnPastTheGoal) {
  const auto inference = walker(goalsAt({{3, 0}}), {1.3, 0});
  EXPECT_GT(predictPaths(inference, {4.0, 0.2})[0].positions.back().x, 4.5);            // 5.2 m walked
  EXPECT_NEAR(predictPaths(inference, oldRollout())[0].positions.back().x, 3.0, 1e-9);  // stopped on it
}

TEST(Prediction, RefusesATurnTimeThatIsNotPositive) {
  const auto inference = walker(goalsAt({{3, 0}}), {1.3, 0});
  PredictionParams p;
  p.turn_time_s = 0.0;
  EXPECT_THROW(predictPaths(inference, p), std::invalid_argument);
  p.turn_time_s = std::nan("");
  EXPECT_THROW(predictPaths(inference, p), std::invalid_argument);
  p.model = PathModel::kMostLikelyGoal;  // does not use it
  EXPECT_NO_THROW(predictPaths(inference, p));
}

TEST(InferenceStage, PathsAreThePredictionOfTheBeliefsAndARefusalKeepsThem) {
  InferenceParams params;
  PredictionParams prediction{2.0, 0.2};
  InferenceStage stage(goalsAt({{10, 0}, {0, 10}}), params, prediction);
  SerialFor serial;
  std::vector<ObservedAgent> a{{1, {0, 0}, {1.3, 0}}, {2, {0, 3}, {0, 1.3}}};
  ASSERT_TRUE(stage.infer(0.0, a, serial));
  for (auto& x : a) x.position += x.velocity * 0.1;
  ASSERT_TRUE(stage.infer(0.1, a, serial));
  ASSERT_TRUE(stage.predict(serial));
  const auto expected = predictPaths(stage.inference(), prediction);
  ASSERT_EQ(stage.paths().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(stage.paths()[i].id, expected[i].id);
    ASSERT_EQ(stage.paths()[i].positions.size(), 10u);
    for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(stage.paths()[i].positions[k], expected[i].positions[k]);
  }
  // The same stamp again: refused, the beliefs stand.
  const std::vector<double> before = stage.inference().belief(1)->posterior;
  EXPECT_FALSE(stage.infer(0.1, a, serial));
  EXPECT_EQ(stage.inference().belief(1)->posterior, before);
  // No horizon: no paths, and that is no refusal; bad prediction parameters are one.
  InferenceStage no_paths(goalsAt({{10, 0}}), params, {0.0, 0.2});
  ASSERT_TRUE(no_paths.infer(0.0, a, serial));
  EXPECT_TRUE(no_paths.predict(serial));
  EXPECT_TRUE(no_paths.paths().empty());
  PredictionParams bad{2.0, 0.2};
  bad.turn_time_s = -1.0;
  InferenceStage refused(goalsAt({{10, 0}}), params, bad);
  ASSERT_TRUE(refused.infer(0.0, a, serial));
  EXPECT_FALSE(refused.predict(serial));
  EXPECT_TRUE(refused.paths().empty());
}

}  // namespace
}  // namespace intent::inference
