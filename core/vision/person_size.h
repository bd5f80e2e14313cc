#pragma once
// How tall a person standing at a place looks in a camera's image, from the calibration alone:
// the foot pixel goes to the ground, the points on the ground and person_height_m above it come
// back into the image, and their vertical distance is the height a person there would have.
//
// A detector's box that is far from that height is not a person standing there, whatever the
// detector's score: a traffic cone or a bag (a third of the height), or a person whose legs are
// hidden, and then the box's bottom is not their feet and its ground point is wrong as well.
// Every detection source gates its boxes with it, so no camera needs pixel sizes of its own.

#include <optional>

#include "geometry/vec2.h"
#include "tracking/detection.h"
#include "vision/camera.h"

namespace intent::vision {

struct PersonSizeGate {
  // Adult height, m.
  double person_height_m = 1.75;
  // A box passes when its height is within this fraction of the expected one: real heights
  // (children to tall adults, about +-20 %), feet lost in the image, the calibration's own error.
  double height_tolerance = 0.35;
};

// Height in pixels of a person with their feet at this pixel; nullopt where the pixel's ray
// misses the ground or the head would be behind the camera.
std::optional<double> expectedPersonHeightPx(const Camera& camera, Vec2 foot_px, double person_height_m);

// Whether a box's height (its bottom centre taken as the feet) is a standing person's there.
// False where the expected height cannot be computed.
bool personSized(const Camera& camera, const tracking::BoxPx& box, const PersonSizeGate& gate);

// Throws std::invalid_argument unless the height is positive and the tolerance in (0, 1).
void checkPersonSizeGate(const PersonSizeGate& gate);

}  // namespace intent::vision
