#pragma once
// Point-in-polygon on the ground plane (camera fields of view, floor regions).

#include <span>

#include "geometry/vec2.h"

namespace intent {

// Even-odd rule: inside when a ray from q crosses the border an odd number of times. A polygon
// of fewer than three vertices contains nothing.
inline bool insidePolygon(std::span<const Vec2> polygon, Vec2 q) {
  if (polygon.size() < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

}  // namespace intent
