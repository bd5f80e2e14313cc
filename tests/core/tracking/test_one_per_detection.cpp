#include "tracking/one_per_detection.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace intent::tracking {
namespace {

Detection at(Vec2 where) {
  Detection d;
  d.ground_m = where;
  return d;
}

TEST(OnePerDetection, PiecesOfOneDetectionsCloudBecomeOneComponent) {
  // Two pieces 0.4 m apart around one detection, a person with a detection of their own, and a
  // cloud coasting with no detection near.
  std::vector<GaussianComponent> comps{{0.3, {0.0, 0.0}, {0.01, 0.0, 0.01}},
                                       {0.3, {3.0, 0.0}, {0.01, 0.0, 0.01}},
                                       {0.1, {0.4, 0.0}, {0.01, 0.0, 0.01}},
                                       {0.1, {8.0, 0.0}, {0.01, 0.0, 0.01}}};
  std::vector<Vec2> velocities{{1.0, 0.0}, {0.0, 1.0}, {2.0, 0.0}, {0.0, 0.0}};
  const std::vector<Detection> detections{at({0.2, 0.0}), at({3.0, 0.1})};
  mergeComponentsOfOneDetection(comps, velocities, detections, 1.0);
  ASSERT_EQ(comps.size(), 3u);
  ASSERT_EQ(velocities.size(), 3u);
  EXPECT_DOUBLE_EQ(comps[0].weight, 0.4);
  EXPECT_NEAR(comps[0].mean.x, 0.1, 1e-12);                 // weighted 3:1
  EXPECT_NEAR(comps[0].covariance.xx, 0.01 + 0.03, 1e-12);  // the pieces' spread is the union's
  EXPECT_NEAR(comps[0].covariance.yy, 0.01, 1e-12);
  EXPECT_NEAR(velocities[0].x, 1.25, 1e-12);
  EXPECT_EQ(comps[1].mean.x, 3.0);
  EXPECT_EQ(velocities[1].y, 1.0);
  EXPECT_EQ(comps[2].mean.x, 8.0);
}

TEST(OnePerDetection, NoDetectionsChangeNothingAndVelocitiesMustMatch) {
  std::vector<GaussianComponent> comps{{0.5, {0.0, 0.0}, {0.01, 0.0, 0.01}}, {0.5, {0.3, 0.0}, {0.01, 0.0, 0.01}}};
  std::vector<Vec2> velocities(2);
  mergeComponentsOfOneDetection(comps, velocities, {}, 1.0);
  EXPECT_EQ(comps.size(), 2u);
  velocities.pop_back();
  EXPECT_THROW(mergeComponentsOfOneDetection(comps, velocities, {}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace intent::tracking
