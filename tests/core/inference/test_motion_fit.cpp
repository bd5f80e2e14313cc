#include "inference/motion_fit.h"

#include <gtest/gtest.h>

#include <random>

namespace intent::inference {
namespace {

TEST(MotionFit, WithNoSamplesGivesTheDefaults) {
  const MotionFitParams p;
  const FittedMotion f = MotionFit(p).estimate();
  EXPECT_DOUBLE_EQ(f.preferred_speed_mps, p.default_preferred_speed_mps);
  EXPECT_DOUBLE_EQ(f.max_acceleration_mps2, p.default_max_acceleration_mps2);
  EXPECT_DOUBLE_EQ(f.velocity_noise.xx, p.default_velocity_sigma_mps * p.default_velocity_sigma_mps);
}

TEST(MotionFit, OneSampleMovesTheEstimateOnlyPartWayNoZeroPadding) {
  MotionFit fit;
  fit.add(0.0, {0.4, 0.0});  // a slow first sample must not drag the speed to 0 or to 0.4
  const double v = fit.estimate().preferred_speed_mps;
  EXPECT_GT(v, 0.4);
  EXPECT_LT(v, 1.3);
}

TEST(MotionFit, LearnsSpeedAndNoiseOfALongTrack) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 0.2);
  MotionFitParams p;
  p.window_samples = 200;
  MotionFit fit(p);
  for (int i = 0; i < 200; ++i) fit.add(0.1 * i, {0.9 + noise(rng), noise(rng)});
  const FittedMotion f = fit.estimate();
  EXPECT_NEAR(f.preferred_speed_mps, 0.92, 0.05);
  EXPECT_NEAR(std::sqrt(f.velocity_noise.xx), 0.2, 0.04);
  EXPECT_NEAR(std::sqrt(f.velocity_noise.yy), 0.2, 0.04);
  EXPECT_GE(f.max_speed_mps, f.preferred_speed_mps);
}

TEST(MotionFit, ATrackerJumpDoesNotInflateTheNoise) {
  MotionFitParams p;
  p.window_samples = 100;
  MotionFit clean(p), jumpy(p);
  for (int i = 0; i < 100; ++i) {
    const Vec2 v{1.0 + 0.05 * ((i % 2) ? 1 : -1), 0.0};
    clean.add(0.1 * i, v);
    jumpy.add(0.1 * i, i == 50 ? Vec2{8.0, -6.0} : v);
  }
  EXPECT_NEAR(jumpy.estimate().velocity_noise.xx, clean.estimate().velocity_noise.xx,
              0.25 * clean.estimate().velocity_noise.xx);
}

TEST(MotionFit, CovarianceIsFlooredOnEveryAxis) {
  MotionFit fit;
  for (int i = 0; i < 50; ++i) fit.add(0.1 * i, {1.0, 0.0});  // perfectly steady
  const Covariance2 c = fit.estimate().velocity_noise;
  const double floor_sq = 0.1 * 0.1;
  EXPECT_GE(c.xx, floor_sq - 1e-15);
  EXPECT_GE(c.yy, floor_sq - 1e-15);
  const Covariance2 thin = flooredCovariance({1.0, 0.999, 1.0}, 0.1);  // nearly singular
  EXPECT_GE(thin.xx * thin.yy - thin.xy * thin.xy, 0.99 * 0.01 * 1.999);
}

TEST(MotionFit, RejectsStampsThatGoBack) {
  MotionFit fit;
  fit.add(1.0, {1, 0});
  EXPECT_THROW(fit.add(1.0, {1, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::inference
