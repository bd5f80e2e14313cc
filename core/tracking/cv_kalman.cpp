#include "tracking/cv_kalman.h"

#include <algorithm>
#include <limits>

namespace intent::tracking {

CvKalman CvKalman::start(Vec2 position, const Covariance2& position_covariance, Vec2 velocity, double speed_std_mps) {
  CvKalman k;
  k.x[0] = position.x, k.x[1] = position.y, k.x[2] = velocity.x, k.x[3] = velocity.y;
  k.p[0] = position_covariance.xx, k.p[1] = k.p[4] = position_covariance.xy, k.p[5] = position_covariance.yy;
  k.p[10] = k.p[15] = speed_std_mps * speed_std_mps;
  return k;
}

void CvKalman::predict(double dt, double acceleration_noise_mps2) {
  // F = [I dt I; 0 I]; Q from white acceleration.
  x[0] += dt * x[2];
  x[1] += dt * x[3];
  const double f[16] = {1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1};
  double fp[16] = {}, fpft[16] = {};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) fp[i * 4 + j] += f[i * 4 + k] * p[k * 4 + j];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) fpft[i * 4 + j] += fp[i * 4 + k] * f[j * 4 + k];
  const double q = acceleration_noise_mps2 * acceleration_noise_mps2;
  const double dt2 = dt * dt, dt3 = dt2 * dt / 2.0, dt4 = dt2 * dt2 / 4.0;
  fpft[0] += q * dt4;
  fpft[2] += q * dt3;
  fpft[8] += q * dt3;
  fpft[10] += q * dt2;
  fpft[5] += q * dt4;
  fpft[7] += q * dt3;
  fpft[13] += q * dt3;
  fpft[15] += q * dt2;
  std::copy(fpft, fpft + 16, p);
}

double CvKalman::mahalanobisSq(Vec2 z, const Covariance2& r) const {
  const auto inv = inverse(positionCovariance() + r);
  if (!inv) return std::numeric_limits<double>::infinity();
  return quadraticForm(*inv, z - position());
}

void CvKalman::correct(Vec2 z, const Covariance2& r) {
  // H = [I 0]; S = P_pp + R; K = P H^T S^-1.
  const auto inv = inverse(positionCovariance() + r);
  if (!inv) return;  // a degenerate measurement carries no information
  double k[8];       // 4x2
  for (int i = 0; i < 4; ++i) {
    k[i * 2 + 0] = p[i * 4 + 0] * inv->xx + p[i * 4 + 1] * inv->xy;
    k[i * 2 + 1] = p[i * 4 + 0] * inv->xy + p[i * 4 + 1] * inv->yy;
  }
  const double y0 = z.x - x[0], y1 = z.y - x[1];
  for (int i = 0; i < 4; ++i) x[i] += k[i * 2] * y0 + k[i * 2 + 1] * y1;
  double next[16];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      next[i * 4 + j] = p[i * 4 + j] - (k[i * 2] * p[0 * 4 + j] + k[i * 2 + 1] * p[1 * 4 + j]);
  std::copy(next, next + 16, p);
}

}  // namespace intent::tracking
