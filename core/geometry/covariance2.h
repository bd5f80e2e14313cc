#pragma once
// A symmetric 2x2 covariance on the ground plane (units: m^2 for positions, (m/s)^2 for
// velocities), with the few operations the trackers need.

#include <optional>

#include "geometry/vec2.h"

namespace intent {

struct Covariance2 {
  double xx = 0.0;
  double xy = 0.0;
  double yy = 0.0;

  constexpr Covariance2 operator+(const Covariance2& o) const { return {xx + o.xx, xy + o.xy, yy + o.yy}; }
  constexpr double determinant() const { return xx * yy - xy * xy; }
};

// The inverse; nullopt when the matrix is not positive definite.
inline std::optional<Covariance2> inverse(const Covariance2& c) {
  const double det = c.determinant();
  if (!(det > 0.0) || !(c.xx > 0.0)) return std::nullopt;
  return Covariance2{c.yy / det, -c.xy / det, c.xx / det};
}

// d^T C^-1 d given C^-1.
constexpr double quadraticForm(const Covariance2& inv, Vec2 d) {
  return inv.xx * d.x * d.x + 2.0 * inv.xy * d.x * d.y + inv.yy * d.y * d.y;
}

}  // namespace intent
