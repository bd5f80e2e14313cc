#pragma once
// Questions about who is near whom among many points, answered from a grid of cells as wide as
// the distance asked about, so that each point meets only the points of the nine cells around
// it instead of every other point. Answers are exactly those of the all-pairs loops they
// replace (the same distance test on the same pairs that could pass it).

#include <span>
#include <vector>

#include "geometry/vec2.h"

namespace intent::tracking {

// For each point, true when no other point is closer than distance_m (norm(p_i - p_k) < d).
std::vector<bool> aloneWithin(std::span<const Vec2> points, double distance_m);

}  // namespace intent::tracking
