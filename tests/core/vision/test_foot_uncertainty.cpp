#include "vision/foot_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vision/pinhole_camera.h"

namespace intent::vision {
namespace {

// A camera 5 m up at the origin looking along +x, tilted down 20 degrees, 800 px focal length.
PinholeCamera tiltedCamera() {
  PinholeCalibration c;
  c.width = 1280, c.height = 720;
  c.k[0] = 800, c.k[2] = 640, c.k[4] = 800, c.k[5] = 360, c.k[8] = 1;
  const double tilt = 20.0 * M_PI / 180.0;
  // Camera axes in world: x_cam = -y_world, y_cam (down) and z_cam (forward) tilted about y_cam.
  const double s = std::sin(tilt), co = std::cos(tilt);
  const double r[9] = {0, -1, 0, -s, 0, -co, co, 0, -s};
  std::copy(r, r + 9, c.r);
  // t = -R * centre, centre (0, 0, 5) m.
  for (int i = 0; i < 3; ++i) c.t[i] = -r[i * 3 + 2] * 5.0;
  c.world_unit_m = 1.0;
  return PinholeCamera("tilted", c);
}

TEST(FootUncertainty, IsLongAlongTheViewingRayAndGrowsWithDistance) {
  const PinholeCamera camera = tiltedCamera();
  FootUncertaintyParams params;
  params.calibration_std_m = 0.0;
  double previous_radial = 0.0;
  for (const double x : {8.0, 14.0, 20.0}) {
    const auto px = camera.worldToImage({x, 0.0, 0.0});
    ASSERT_TRUE(px);
    const auto head = camera.worldToImage({x, 0.0, 1.75});
    ASSERT_TRUE(head);
    const auto cov = footCovariance(camera, *px, px->y - head->y, params);
    ASSERT_TRUE(cov);
    // The ray runs along x: the radial (xx) spread dominates the sideways (yy) one.
    EXPECT_GT(cov->xx, 4.0 * cov->yy) << "at " << x << " m";
    EXPECT_GT(cov->xx, previous_radial);
    previous_radial = cov->xx;
  }
}

TEST(FootUncertainty, CalibrationErrorIsAFloorOnEveryAxis) {
  const PinholeCamera camera = tiltedCamera();
  FootUncertaintyParams params;
  params.horizontal_fraction = params.vertical_fraction = 0.0;
  params.calibration_std_m = 0.3;
  const auto px = camera.worldToImage({10.0, 1.0, 0.0});
  ASSERT_TRUE(px);
  const auto cov = footCovariance(camera, *px, 100.0, params);
  ASSERT_TRUE(cov);
  EXPECT_NEAR(cov->xx, 0.09, 1e-12);
  EXPECT_NEAR(cov->yy, 0.09, 1e-12);
  EXPECT_NEAR(cov->xy, 0.0, 1e-12);
}

TEST(FootUncertainty, APixelAboveTheHorizonHasNone) {
  const PinholeCamera camera = tiltedCamera();
  EXPECT_FALSE(footCovariance(camera, {640, 0}, 100.0));
}

}  // namespace
}  // namespace intent::vision
