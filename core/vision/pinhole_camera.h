#pragma once
// OpenCV's pinhole camera with radial-tangential distortion (k1, k2, p1, p2, k3):
// X_cam = R X_world + t, pixels through K.

#include "vision/camera.h"

namespace intent::vision {

struct PinholeCalibration {
  int width = 0, height = 0;    // px
  double k[9] = {};             // K, row-major, px
  double dist[5] = {};          // k1, k2, p1, p2, k3
  double r[9] = {};             // world to camera, row-major
  double t[3] = {};             // in world_unit_m units (see below)
  double world_unit_m = 0.001;  // the calibration's world unit: 0.001 for millimetres
};

class PinholeCamera final : public Camera {
 public:
  PinholeCamera(std::string name, const PinholeCalibration& calibration);

  std::optional<Vec2> worldToImage(const Vec3& world_m) const override;
  std::optional<Vec2> imageToGround(Vec2 pixel) const override;
  Vec3 centre() const override { return centre_m_; }

 private:
  Vec2 distort(Vec2 normalised) const;
  Vec2 undistort(Vec2 distorted) const;

  PinholeCalibration c_;
  double t_m_[3];
  Vec3 centre_m_;
};

}  // namespace intent::vision
