#include "vision/pinhole_camera.h"

#include <cmath>
#include <stdexcept>

namespace intent::vision {

PinholeCamera::PinholeCamera(std::string name, const PinholeCalibration& calibration)
    : Camera(std::move(name), calibration.width, calibration.height), c_(calibration) {
  if (!(c_.width > 0 && c_.height > 0) || !(c_.k[0] > 0) || !(c_.k[4] > 0) || !(c_.world_unit_m > 0))
    throw std::invalid_argument("pinhole calibration " + this->name() + ": sizes, focal lengths and units must be > 0");
  for (int i = 0; i < 3; ++i) t_m_[i] = c_.t[i] * c_.world_unit_m;
  const double* r = c_.r;
  centre_m_ = {-(r[0] * t_m_[0] + r[3] * t_m_[1] + r[6] * t_m_[2]), -(r[1] * t_m_[0] + r[4] * t_m_[1] + r[7] * t_m_[2]),
               -(r[2] * t_m_[0] + r[5] * t_m_[1] + r[8] * t_m_[2])};
}

Vec2 PinholeCamera::distort(Vec2 p) const {
  const double k1 = c_.dist[0], k2 = c_.dist[1], p1 = c_.dist[2], p2 = c_.dist[3], k3 = c_.dist[4];
  const double r2 = p.x * p.x + p.y * p.y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {p.x * radial + 2.0 * p1 * p.x * p.y + p2 * (r2 + 2.0 * p.x * p.x),
          p.y * radial + p1 * (r2 + 2.0 * p.y * p.y) + 2.0 * p2 * p.x * p.y};
}

Vec2 PinholeCamera::undistort(Vec2 d) const {
  // Fixed-point iteration, as cv::undistortPoints does: p = (d - tangential(p)) / radial(p).
  const double k1 = c_.dist[0], k2 = c_.dist[1], p1 = c_.dist[2], p2 = c_.dist[3], k3 = c_.dist[4];
  Vec2 p = d;
  for (int i = 0; i < 50; ++i) {
    const double r2 = p.x * p.x + p.y * p.y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const Vec2 tangential{2.0 * p1 * p.x * p.y + p2 * (r2 + 2.0 * p.x * p.x),
                          p1 * (r2 + 2.0 * p.y * p.y) + 2.0 * p2 * p.x * p.y};
    const Vec2 next = (d - tangential) / radial;
    if (normSq(next - p) < 1e-24) return next;
    p = next;
  }
  return p;
}

std::optional<Vec2> PinholeCamera::worldToImage(const Vec3& w) const {
  const double* r = c_.r;
  const double xc = r[0] * w.x + r[1] * w.y + r[2] * w.z + t_m_[0];
  const double yc = r[3] * w.x + r[4] * w.y + r[5] * w.z + t_m_[1];
  const double zc = r[6] * w.x + r[7] * w.y + r[8] * w.z + t_m_[2];
  if (!(zc > 0.0)) return std::nullopt;
  const Vec2 d = distort({xc / zc, yc / zc});
  const double* k = c_.k;
  return Vec2{k[0] * d.x + k[1] * d.y + k[2], k[4] * d.y + k[5]};
}

std::optional<Vec2> PinholeCamera::imageToGround(Vec2 pixel) const {
  const double* k = c_.k;
  const double yd = (pixel.y - k[5]) / k[4];
  const double xd = (pixel.x - k[2] - k[1] * yd) / k[0];
  const Vec2 p = undistort({xd, yd});
  const double* r = c_.r;
  const Vec3 d{r[0] * p.x + r[3] * p.y + r[6], r[1] * p.x + r[4] * p.y + r[7], r[2] * p.x + r[5] * p.y + r[8]};
  return rayToGround(centre_m_, d);
}

}  // namespace intent::vision
