#pragma once
// One component per detection. KClusterize can cut one person's particle cloud in two (a cloud
// wider than about a quarter of its scale q fragments); both pieces would then travel to fusion
// as two people, one of them a ghost beside the person. Components whose nearest detection
// within gate_m is the same detection are such pieces: they are moment-matched into one (weights
// summed; mean, covariance and velocity of the union), in the heaviest one's place. A component
// with no detection that close (a person the detector missed this step, whose cloud coasts)
// stays as it is, and so do two components with a detection each: the detector told them apart.

#include <span>
#include <vector>

#include "tracking/detection.h"
#include "tracking/kclusterize.h"

namespace intent::tracking {

// The index of the detection nearest to `where` (ground, m) within gate_m, or -1: the detection a
// component belongs to.
int nearestDetection(Vec2 where, std::span<const Detection> detections, double gate_m);

// components and velocities are parallel (velocities[i] is components[i]'s, m/s) and ordered
// heaviest first, as KClusterize returns them; both are rewritten in place.
void mergeComponentsOfOneDetection(std::vector<GaussianComponent>& components, std::vector<Vec2>& velocities,
                                   std::span<const Detection> detections, double gate_m);

}  // namespace intent::tracking
