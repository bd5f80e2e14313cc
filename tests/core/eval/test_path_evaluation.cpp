#include "eval/path_evaluation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace intent::eval {
namespace {

// Two people walking straight at 1.3 m/s toward goals ahead of them, never near each other,
// 0.4 s per sample, 30 samples.
std::vector<TrajectorySample> straightWalkers() {
  std::vector<TrajectorySample> samples;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.4 * k;
    samples.push_back({t, 1, {-10.0 + 1.3 * t, 0.0}});
    samples.push_back({t, 2, {20.0, -10.0 + 1.3 * t}});  // 15 m or more to the side
  }
  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id); });
  return samples;
}

TEST(PathEvaluation, EveryFullWindowIsScoredAndAStraightWalkIsPredictedExactly) {
  const std::vector<inference::Goal> goals{{0, "e", {30, 0}, 1}, {1, "n", {20, 30}, 1}};
  const PathResult r = evaluatePaths(straightWalkers(), goals, {});
  // 30 samples hold 30 - 20 + 1 = 11 windows of 8 + 12, per person.
  EXPECT_EQ(r.constant_velocity.windows, 22u);
  EXPECT_NEAR(r.constant_velocity.ade(), 0.0, 1e-9);
  EXPECT_NEAR(r.constant_velocity.fde(), 0.0, 1e-9);
  EXPECT_EQ(r.served.windows, 22u);
  EXPECT_EQ(r.most_likely_goal.windows, 22u);
  // Far from each other and heading straight at their goals: the rollouts walk straight too,
  // at the fitted preferred speed (1.3 m/s, the speed walked).
  EXPECT_LT(r.served.ade(), 0.05);
  EXPECT_LT(r.most_likely_goal.ade(), 0.05);
  EXPECT_LT(r.posterior_weighted.fde(), 0.2);
}

TEST(PathEvaluation, OnlyTheNamedPeopleAndFullWindowsCount) {
  auto samples = straightWalkers();
  PathEvalParams params;
  params.scored_ids = {2};
  EXPECT_EQ(evaluatePaths(samples, {}, {}, params).constant_velocity.windows, 11u);
  // A missing sample of person 2 at stamp index 15 breaks every window holding it.
  samples.erase(std::find_if(samples.begin(), samples.end(),
                             [](const auto& s) { return s.id == 2 && std::abs(s.t_s - 6.0) < 1e-9; }));
  EXPECT_EQ(evaluatePaths(samples, {}, {}, params).constant_velocity.windows, 0u);
}

// One person accelerating along x, x_k = k²/2 m at 0.4 s per sample, from sample `from`.
// Constant velocity from sample i (step x_i − x_{i−1} = i − ½) misses sample i + j by
// j(j + 1)/2 m whatever i is.
std::vector<TrajectorySample> accelerating(std::uint64_t id, int samples, int from = 0) {
  std::vector<TrajectorySample> out;
  for (int k = 0; k < samples; ++k)
    out.push_back({0.4 * (from + k), id, {0.5 * k * k, 10.0 * static_cast<double>(id)}});
  return out;
}

TEST(PathEvaluation, PartialWindowsScoreTheLastWindowsOfATrackOnTheFutureTheyHold) {
  PathEvalParams partial;
  partial.windows = WindowRule::kPartial;
  // 12 samples: no full window of 8 + 12; partial windows end at samples 7, 8, 9 with 4, 3
  // and 2 future samples. Errors j(j+1)/2 over j = 1..m: ADE 5, 10/3, 2; FDE 10, 6, 3.
  const auto short_track = accelerating(1, 12);
  EXPECT_EQ(evaluatePaths(short_track, {}, {}).constant_velocity.windows, 0u);
  const PathErrors e = evaluatePaths(short_track, {}, {}, partial).constant_velocity;
  EXPECT_EQ(e.windows, 3u);
  EXPECT_NEAR(e.ade(), (5.0 + 10.0 / 3.0 + 2.0) / 3.0, 1e-9);
  EXPECT_NEAR(e.fde(), (10.0 + 6.0 + 3.0) / 3.0, 1e-9);
  // At least 3 future samples: the window with 2 goes.
  partial.min_predicted = 3;
  const PathErrors three = evaluatePaths(short_track, {}, {}, partial).constant_velocity;
  EXPECT_EQ(three.windows, 2u);
  EXPECT_NEAR(three.fde(), 8.0, 1e-9);
  partial.min_predicted = 2;
  // 9 samples hold no window of 8 observed and 2 future.
  EXPECT_EQ(evaluatePaths(accelerating(1, 9), {}, {}, partial).constant_velocity.windows, 0u);
}

TEST(PathEvaluation, PartialWindowsArePerPersonAndHoldTheFullOnesToo) {
  // 25 samples: 6 full windows (ADE mean of j(j+1)/2 over 1..12 = 728/24 m, FDE 78 m); partial
  // adds the 10 ending at samples 13..22 with 11..2 future samples. A second person starting 3
  // samples later with 11 samples adds 2 partial windows and no full one.
  auto samples = accelerating(1, 25);
  for (const auto& s : accelerating(2, 11, 3)) samples.push_back(s);
  std::sort(samples.begin(), samples.end(),
            [](const auto& a, const auto& b) { return a.t_s < b.t_s || (a.t_s == b.t_s && a.id < b.id); });
  PathEvalParams only_first;
  only_first.scored_ids = {1};
  const PathErrors full = evaluatePaths(samples, {}, {}, only_first).constant_velocity;
  EXPECT_EQ(full.windows, 6u);
  EXPECT_NEAR(full.ade(), 728.0 / 24.0, 1e-9);
  EXPECT_NEAR(full.fde(), 78.0, 1e-9);
  PathEvalParams partial;
  partial.windows = WindowRule::kPartial;
  const std::vector<inference::Goal> goals{{0, "east", {400, 10}, 1}, {1, "west", {-400, 10}, 1}};
  const PathResult r = evaluatePaths(samples, goals, {}, partial);
  EXPECT_EQ(r.constant_velocity.windows, 16u + 2u);
  // The product is scored on the same windows, on the future samples they hold.
  EXPECT_EQ(r.served.windows, r.constant_velocity.windows);
  EXPECT_EQ(r.most_likely_goal.windows, r.constant_velocity.windows);
  EXPECT_EQ(r.posterior_weighted.windows, r.constant_velocity.windows);
  partial.scored_ids = {1};
  double fde_sum = 6 * 78.0;
  for (int m = 11; m >= 2; --m) fde_sum += m * (m + 1) / 2.0;
  const PathErrors first = evaluatePaths(samples, {}, {}, partial).constant_velocity;
  EXPECT_EQ(first.windows, 16u);
  EXPECT_NEAR(first.fde(), fde_sum / 16.0, 1e-9);
}

TEST(PathEvaluation, ImpossibleWindowParametersAreRefused) {
  PathEvalParams bad;
  bad.min_predicted = 13;
  EXPECT_THROW(evaluatePaths(accelerating(1, 30), {}, {}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace intent::eval
