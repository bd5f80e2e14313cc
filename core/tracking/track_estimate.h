#pragma once
// What every tracker reports for a person at a stamp.

#include <cstdint>

#include "geometry/vec2.h"

namespace intent::tracking {

struct TrackEstimate {
  std::uint64_t id;
  Vec2 position_m;
  Vec2 velocity_mps;
  double covariance_xx, covariance_xy, covariance_yy;  // position, m^2
  double age_s;
};

}  // namespace intent::tracking
