#pragma once
// What a camera's detector reports, already on the ground plane.

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/covariance2.h"
#include "geometry/vec2.h"
#include "tracking/appearance.h"

namespace intent::tracking {

struct BoxPx {
  double left = 0, top = 0, width = 0, height = 0;  // image pixels
};

struct Detection {
  int camera = 0;
  Vec2 ground_m;       // the person's foot point on the ground plane
  double score = 0.0;  // the detector's own scale
  BoxPx box;
  std::optional<Vec2> file_ground_m;  // world point the source file itself gives (a check only)
  // How far off ground_m may be (m^2): long along the camera's viewing ray. Zero when the source
  // does not know; trackers then use their own isotropic noise.
  Covariance2 ground_covariance_m2;
  Appearance appearance{};  // the box's colour histogram, when the source has the image
};

struct DetectionFrame {
  std::int64_t frame = 0;  // MOTChallenge numbering (from 1)
  double stamp_s = 0.0;
  std::vector<Detection> detections;
};

}  // namespace intent::tracking
