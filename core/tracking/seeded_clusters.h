#pragma once
// Clustering a camera's particles when this step's detections are known: the detector has
// already told people apart, even two standing closer than KClusterize's scale q, so each
// detection is a cluster of the particles nearer to it than to any other detection and within
// q; KClusterize clusters the rest (people the detections missed, whose clouds coast on).
// Detections closer than KClusterize's merge distance are one person boxed twice.

#include <span>
#include <vector>

#include "tracking/detection.h"
#include "tracking/kclusterize.h"

namespace intent::tracking {

std::vector<GaussianComponent> clustersAtDetections(std::span<const WeightedPoint> points,
                                                    std::span<const Detection> detections,
                                                    const KClusterizeParams& params);

}  // namespace intent::tracking
