#include "vision/camera.h"

#include <algorithm>
#include <cmath>

namespace intent::vision {

std::optional<Vec2> rayToGround(const Vec3& origin, const Vec3& direction) {
  if (!(direction.z < 0.0) || !(origin.z > 0.0)) return std::nullopt;
  const double s = -origin.z / direction.z;
  return Vec2{origin.x + s * direction.x, origin.y + s * direction.y};
}

std::vector<Vec2> Camera::groundFootprint(double max_range_m, int samples_per_edge) const {
  const double w = width_, h = height_;
  std::vector<Vec2> border;
  for (int i = 0; i < samples_per_edge; ++i) border.push_back({w * i / samples_per_edge, 0.0});
  for (int i = 0; i < samples_per_edge; ++i) border.push_back({w, h * i / samples_per_edge});
  for (int i = 0; i < samples_per_edge; ++i) border.push_back({w - w * i / samples_per_edge, h});
  for (int i = 0; i < samples_per_edge; ++i) border.push_back({0.0, h - h * i / samples_per_edge});
  const Vec3 c = centre();
  const Vec2 foot{c.x, c.y};
  std::vector<Vec2> polygon;
  for (const Vec2& pixel : border) {
    const auto g = imageToGround(pixel);
    if (!g) continue;  // above the horizon: the nearer border points bound the footprint
    const Vec2 from_foot = *g - foot;
    polygon.push_back(norm(from_foot) > max_range_m ? foot + normalized(from_foot) * max_range_m : *g);
  }
  // Image order (u right, v down) traced on the ground comes out clockwise or counter-clockwise
  // depending on the camera; return counter-clockwise (positive area).
  double area2 = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) area2 += det(polygon[i], polygon[(i + 1) % polygon.size()]);
  if (area2 < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

}  // namespace intent::vision
