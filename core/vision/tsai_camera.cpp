#include "vision/tsai_camera.h"

#include <cmath>
#include <stdexcept>

namespace intent::vision {

TsaiCamera::TsaiCamera(std::string name, const TsaiCalibration& calibration)
    : Camera(std::move(name), calibration.width, calibration.height), c_(calibration) {
  if (!(c_.width > 0 && c_.height > 0) || !(c_.dpx_mm > 0) || !(c_.dpy_mm > 0) || !(c_.focal_mm > 0) || !(c_.sx > 0))
    throw std::invalid_argument("Tsai calibration " + this->name() + ": sizes, focal length and sx must be > 0");
  const double sa = std::sin(c_.rx_rad), ca = std::cos(c_.rx_rad);
  const double sb = std::sin(c_.ry_rad), cb = std::cos(c_.ry_rad);
  const double sg = std::sin(c_.rz_rad), cg = std::cos(c_.rz_rad);
  const double r[9] = {cb * cg,
                       cg * sa * sb - ca * sg,
                       sa * sg + ca * cg * sb,
                       cb * sg,
                       sa * sb * sg + ca * cg,
                       ca * sb * sg - cg * sa,
                       -sb,
                       cb * sa,
                       ca * cb};
  for (int i = 0; i < 9; ++i) r_[i] = r[i];
  // Centre C = -R^T T.
  centre_m_ = {-(r_[0] * c_.tx_mm + r_[3] * c_.ty_mm + r_[6] * c_.tz_mm) / 1000.0,
               -(r_[1] * c_.tx_mm + r_[4] * c_.ty_mm + r_[7] * c_.tz_mm) / 1000.0,
               -(r_[2] * c_.tx_mm + r_[5] * c_.ty_mm + r_[8] * c_.tz_mm) / 1000.0};
}

std::optional<Vec2> TsaiCamera::worldToImage(const Vec3& world_m) const {
  const double x = world_m.x * 1000.0, y = world_m.y * 1000.0, z = world_m.z * 1000.0;
  const double xc = r_[0] * x + r_[1] * y + r_[2] * z + c_.tx_mm;
  const double yc = r_[3] * x + r_[4] * y + r_[5] * z + c_.ty_mm;
  const double zc = r_[6] * x + r_[7] * y + r_[8] * z + c_.tz_mm;
  if (!(zc > 0.0)) return std::nullopt;
  const double xu = c_.focal_mm * xc / zc, yu = c_.focal_mm * yc / zc;
  // Distorted radius from Ru = Rd (1 + kappa1 Rd^2): a few Newton steps from Rd = Ru.
  const double ru = std::sqrt(xu * xu + yu * yu);
  double rd = ru;
  for (int i = 0; i < 20 && ru > 0.0; ++i) {
    const double f = rd * (1.0 + c_.kappa1_per_mm2 * rd * rd) - ru;
    const double df = 1.0 + 3.0 * c_.kappa1_per_mm2 * rd * rd;
    const double step = f / df;
    rd -= step;
    if (std::abs(step) < 1e-12) break;
  }
  const double scale = ru > 0.0 ? rd / ru : 1.0;
  const double xd = xu * scale, yd = yu * scale;
  return Vec2{c_.sx * xd / c_.dpx_mm + c_.cx_px, yd / c_.dpy_mm + c_.cy_px};
}

std::optional<Vec2> TsaiCamera::imageToGround(Vec2 pixel) const {
  const double xd = (pixel.x - c_.cx_px) * c_.dpx_mm / c_.sx;
  const double yd = (pixel.y - c_.cy_px) * c_.dpy_mm;
  const double k = 1.0 + c_.kappa1_per_mm2 * (xd * xd + yd * yd);
  const double xu = xd * k, yu = yd * k;
  // Ray direction in the camera frame (xu, yu, f), to the world by R^T.
  const Vec3 d{r_[0] * xu + r_[3] * yu + r_[6] * c_.focal_mm, r_[1] * xu + r_[4] * yu + r_[7] * c_.focal_mm,
               r_[2] * xu + r_[5] * yu + r_[8] * c_.focal_mm};
  return rayToGround(centre_m_, d);
}

}  // namespace intent::vision
