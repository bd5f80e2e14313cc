#pragma once
// A constant-velocity Kalman filter on the ground plane: state (x, y, vx, vy) in m and m/s,
// driven by white acceleration, observed in position with a full 2x2 covariance. Shared by the
// baseline tracker and global fusion, which differ only in what they feed it.

#include "geometry/covariance2.h"
#include "geometry/vec2.h"

namespace intent::tracking {

struct CvKalman {
  double x[4] = {};   // px, py (m), vx, vy (m/s)
  double p[16] = {};  // covariance, row-major

  // A filter at `position` (covariance `position_covariance`, m^2) with `velocity` known to
  // `speed_std_mps` per axis.
  static CvKalman start(Vec2 position, const Covariance2& position_covariance, Vec2 velocity, double speed_std_mps);

  Vec2 position() const { return {x[0], x[1]}; }
  Vec2 velocity() const { return {x[2], x[3]}; }
  Covariance2 positionCovariance() const { return {p[0], p[1], p[5]}; }

  // x' = F x, P' = F P F^T + Q for a step of dt seconds with acceleration noise std (m/s^2).
  void predict(double dt_s, double acceleration_noise_mps2);
  // Squared Mahalanobis distance of a position measurement z with covariance r (m^2);
  // infinity when the innovation covariance is degenerate.
  double mahalanobisSq(Vec2 z, const Covariance2& r) const;
  // The Kalman update with that measurement.
  void correct(Vec2 z, const Covariance2& r);
};

}  // namespace intent::tracking
