#pragma once
// Tsai's camera model (R. Tsai 1987, as in the PETS 2009 calibration files): rigid transform,
// perspective projection, one radial distortion term on the sensor plane, sensor-to-pixel
// scaling with a horizontal uncertainty factor sx.

#include "vision/camera.h"

namespace intent::vision {

// The numbers of a Tsai calibration file, in its own units.
struct TsaiCalibration {
  int width = 0, height = 0;      // px
  double dpx_mm = 0, dpy_mm = 0;  // effective sensor element size
  double focal_mm = 0;
  double kappa1_per_mm2 = 0;
  double cx_px = 0, cy_px = 0, sx = 1;
  double tx_mm = 0, ty_mm = 0, tz_mm = 0;
  double rx_rad = 0, ry_rad = 0, rz_rad = 0;  // R = Rz * Ry * Rx, world to camera
};

class TsaiCamera final : public Camera {
 public:
  // Throws std::invalid_argument for non-positive sizes, focal length or sx.
  TsaiCamera(std::string name, const TsaiCalibration& calibration);

  std::optional<Vec2> worldToImage(const Vec3& world_m) const override;
  std::optional<Vec2> imageToGround(Vec2 pixel) const override;
  Vec3 centre() const override { return centre_m_; }

 private:
  TsaiCalibration c_;
  double r_[9];  // row-major, world mm -> camera mm
  Vec3 centre_m_;
};

}  // namespace intent::vision
