#pragma once
// How uncertain a foot point on the ground is, given where it came from in the image. A box's
// bottom centre is placed to within some fraction of the person's apparent height; that pixel
// error maps to the ground through the camera, so far from the camera (and at grazing angles)
// the error is long along the viewing ray and short across it. This is what lets views from
// different directions pin a person down between them instead of disagreeing.

#include <optional>

#include "geometry/covariance2.h"
#include "vision/camera.h"

namespace intent::vision {

struct FootUncertaintyParams {
  // Std of the foot's image position as a fraction of the box height: horizontal (where the
  // centre between the feet is) and vertical (where the box ends: feet, shadow, occluder).
  double horizontal_fraction = 0.03;
  double vertical_fraction = 0.06;
  // Added to every axis: the calibration itself is not exact (metres, std).
  double calibration_std_m = 0.4;
};

// Covariance (m^2) of the ground point under `foot_px` for a box `box_height_px` tall; nullopt
// when a pixel near the foot does not see the ground (at the horizon).
std::optional<Covariance2> footCovariance(const Camera& camera, Vec2 foot_px, double box_height_px,
                                          const FootUncertaintyParams& params = {});

}  // namespace intent::vision
