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

// aloneWithin's answer for a few of the points only: for each of `queries` (indices into
// points), true when no other point is closer than distance_m. One pass over the points keeps
// those near the queries' bounding box; the queries meet only them. For the handful of tracks
// one camera updates among a thousand, that is far less than sorting all of them.
std::vector<bool> aloneAmong(std::span<const Vec2> points, std::span<const std::size_t> queries, double distance_m);

}  // namespace intent::tracking
