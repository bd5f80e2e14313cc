#include "motion/velocity_obstacle.h"

#include <algorithm>
#include <cmath>

namespace intent::motion {

namespace {

// Distance from w to the ray {t*dir : t >= 0}.
double distanceToRay(Vec2 w, Vec2 dir) {
  const double t = dot(w, dir);
  return t > 0.0 ? std::abs(det(dir, w)) : norm(w);
}

}  // namespace

Vec2 closestPointOnWall(Vec2 point, const WallSegment& wall) {
  const Vec2 ab = wall.b - wall.a;
  const double len_sq = normSq(ab);
  if (len_sq == 0.0) return wall.a;
  const double t = std::clamp(dot(point - wall.a, ab) / len_sq, 0.0, 1.0);
  return wall.a + t * ab;
}

double penetration(const VelocityObstacle& vo, Vec2 velocity) {
  if (!contains(vo, velocity)) return 0.0;
  const Vec2 w = velocity - vo.apex;
  return std::min(distanceToRay(w, vo.side1), distanceToRay(w, vo.side2));
}

NeighbourObstacle neighbourObstacle(const AgentKinematics& self, const AgentKinematics& other,
                                    double uncertainty_offset_mps, double dt_s, double tie_break_sign) {
  NeighbourObstacle ob;
  ob.relative_position = other.position - self.position;
  ob.other_preferred_velocity = other.preferred_velocity;
  const double combined_radius = self.radius_m + other.radius_m;
  const double distance_sq = normSq(ob.relative_position);
  const double distance = std::sqrt(distance_sq);

  if (distance > combined_radius) {
    ob.overlapping = false;
    const Vec2 u = ob.relative_position / distance;
    // Half-angle alpha of the cone: sin = R/d, cos = sqrt(d^2 - R^2)/d. No trigonometry, so no
    // dependence on the libm's rounding of atan2/asin.
    const double s = combined_radius / distance;
    const double c = std::sqrt(distance_sq - combined_radius * combined_radius) / distance;
    ob.side1 = {u.x * c + u.y * s, -u.x * s + u.y * c};  // u rotated by -alpha
    ob.side2 = {u.x * c - u.y * s, u.x * s + u.y * c};   // u rotated by +alpha
    const double sin_two_alpha = 2.0 * s * c;            // det(side1, side2)
    const Vec2 relative_velocity = self.velocity - other.velocity;
    // The hybrid apex: where a leg of the VO (apex v_k) meets the opposite leg of the RVO
    // (apex (v_j + v_k)/2). The side j is on keeps the reciprocal RVO leg (half the effort, the
    // other agent is expected to do the rest); crossing to the other side means passing the
    // full VO leg. This is what removes the reciprocal dance.
    //   ccw: apex = v_k + t*side1 on the VO's clockwise leg, on the RVO's ccw leg line.
    //   cw:  apex = v_k + t*side2 on the VO's ccw leg, on the RVO's clockwise leg line.
    ob.apex_if_ccw = other.velocity + (0.5 * det(relative_velocity, ob.side2) / sin_two_alpha) * ob.side1;
    ob.apex_if_cw = other.velocity + (-0.5 * det(relative_velocity, ob.side1) / sin_two_alpha) * ob.side2;
    if (uncertainty_offset_mps > 0.0) {
      // Moving the apex back along the bisector u by offset/sin(alpha) moves each leg line
      // outward by exactly offset.
      const Vec2 shift = u * (uncertainty_offset_mps / s);
      ob.apex_if_ccw -= shift;
      ob.apex_if_cw -= shift;
    }
    return ob;
  }

  // Overlapping discs: forbid the half-plane of velocities toward the neighbour, with the
  // boundary placed so that each agent backs off by half the overlap in this step.
  ob.overlapping = true;
  const Vec2 u = distance > 0.0 ? ob.relative_position / distance : Vec2{tie_break_sign, 0.0};
  ob.side1 = perpRight(u);
  ob.side2 = -ob.side1;
  Vec2 apex = 0.5 * (self.velocity + other.velocity) - u * (0.5 * (combined_radius - distance) / dt_s);
  apex -= u * uncertainty_offset_mps;
  ob.apex_if_ccw = apex;
  ob.apex_if_cw = apex;
  return ob;
}

double distanceToWall(Vec2 point, const WallSegment& wall) { return norm(closestPointOnWall(point, wall) - point); }

VelocityObstacle wallObstacle(Vec2 position, double radius_m, const WallSegment& wall, double wall_time_horizon_s,
                              double uncertainty_offset_mps, double dt_s) {
  const Vec2 to_wall = closestPointOnWall(position, wall) - position;
  const double distance = norm(to_wall);
  // Standing on the wall's line: push along its left normal, a fixed convention.
  const Vec2 n = distance > 0.0 ? to_wall / distance : normalized(perpLeft(wall.b - wall.a));
  const double clearance = distance - radius_m;
  const double max_closing_speed = clearance >= 0.0 ? clearance / wall_time_horizon_s : clearance / dt_s;
  return {n * (max_closing_speed - uncertainty_offset_mps), perpRight(n), perpLeft(n)};
}

}  // namespace intent::motion
