#include "planning/floor_guard.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "motion/velocity_obstacle.h"

namespace intent::planning {

namespace {

std::string format(const char* pattern, double a, double b, double c = 0, double d = 0, double e = 0, double f = 0) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, a, b, c, d, e, f);
  return text;
}

// One of the floor's own edges (parseSite adds them to the walls): both ends on one side of it.
bool isFloorEdge(const motion::WallSegment& w, const inference::Region& f) {
  return (w.a.x == f.min.x && w.b.x == f.min.x) || (w.a.x == f.max.x && w.b.x == f.max.x) ||
         (w.a.y == f.min.y && w.b.y == f.min.y) || (w.a.y == f.max.y && w.b.y == f.max.y);
}

bool outsideFloor(Vec2 p, const inference::Region& f) {
  return p.x <= f.min.x || p.x >= f.max.x || p.y <= f.min.y || p.y >= f.max.y;
}

// The command without the part that would move the disc deeper into what it already overlaps:
// out through a floor edge it overlaps (each edge's outward normal, whichever side the centre
// is on), or closer to an interior wall it overlaps. Applied after the planner, so that no
// fallback of the planner's can drive the robot further out.
Vec2 withoutClosing(Vec2 v, Vec2 p, double r, const inference::Region& f, std::span<const motion::WallSegment> walls) {
  if (p.x - f.min.x < r && v.x < 0.0) v.x = 0.0;
  if (f.max.x - p.x < r && v.x > 0.0) v.x = 0.0;
  if (p.y - f.min.y < r && v.y < 0.0) v.y = 0.0;
  if (f.max.y - p.y < r && v.y > 0.0) v.y = 0.0;
  // Two passes: removing the part toward one wall can add some toward another at a corner.
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& w : walls) {
      if (isFloorEdge(w, f)) continue;
      const double d = motion::distanceToWall(p, w);
      if (!(d > 0.0) || d >= r) continue;  // on the line: the planner picks the side
      const Vec2 n = (motion::closestPointOnWall(p, w) - p) / d;
      const double closing = dot(v, n);
      if (closing > 0.0) v -= n * closing;
    }
  return v;
}

}  // namespace

const char* floorPlaceName(FloorPlace place) {
  switch (place) {
    case FloorPlace::kFree:
      return "free";
    case FloorPlace::kInClearance:
      return "in_clearance";
    case FloorPlace::kOutside:
      return "outside";
    case FloorPlace::kStopped:
      return "stopped";
  }
  return "free";
}

FloorCheck checkFloor(Vec2 p, double r, const inference::Region& f, std::span<const motion::WallSegment> walls) {
  FloorCheck c;
  const Vec2 lo{f.min.x + r, f.min.y + r}, hi{f.max.x - r, f.max.y - r};
  if (lo.x > hi.x || lo.y > hi.y) {
    c.place = FloorPlace::kStopped;
    c.free_point = p;
    c.reason = format("the floor (%.2f x %.2f m) cannot hold a robot of radius %.2f m: stopped", f.max.x - f.min.x,
                      f.max.y - f.min.y, r);
    return c;
  }
  c.free_point = {std::clamp(p.x, lo.x, hi.x), std::clamp(p.y, lo.y, hi.y)};
  if (outsideFloor(p, f)) {
    c.place = FloorPlace::kOutside;
    c.reason = format("pose (%.2f, %.2f) is on or beyond the floor's edge: steering back to (%.2f, %.2f)", p.x, p.y,
                      c.free_point.x, c.free_point.y);
    return c;
  }
  const double edge = std::min({p.x - f.min.x, f.max.x - p.x, p.y - f.min.y, f.max.y - p.y});
  if (edge < r) {
    c.place = FloorPlace::kInClearance;
    c.reason = format("%.2f m from the floor's edge, within its radius %.2f m: moving only inward", edge, r);
    return c;
  }
  for (const auto& w : walls) {
    if (isFloorEdge(w, f)) continue;
    const double d = motion::distanceToWall(p, w);
    if (d < r) {
      c.place = FloorPlace::kInClearance;
      c.reason = format("%.2f m from the wall (%.2f, %.2f)-(%.2f, %.2f), within its radius: moving only away from it",
                        d, w.a.x, w.a.y, w.b.x, w.b.y);
      return c;
    }
  }
  return c;
}

GuardedCommand planOnFloor(const RobotState& robot, Vec2 goal, std::span<const PlannedAgent> others,
                           const inference::Region& floor, std::span<const motion::WallSegment> walls,
                           const RobotLimits& limits, const PlannerParams& params) {
  GuardedCommand out;
  out.check = checkFloor(robot.position, limits.radius_m, floor, walls);
  switch (out.check.place) {
    case FloorPlace::kStopped:
      out.command = {};
      return out;
    case FloorPlace::kOutside: {
      // The floor's edges would push it further out (it is on their wrong side): left out, the
      // planner heads for the free point around the people and the interior walls.
      std::vector<motion::WallSegment> interior;
      for (const auto& w : walls)
        if (!isFloorEdge(w, floor)) interior.push_back(w);
      RobotLimits back = limits;
      back.goal_radius_m = 0.0;  // the free point is a way back, not a goal: no "reached" short of it
      out.command = planStep(robot, out.check.free_point, others, interior, back, params);
      out.command.reached = false;
      break;
    }
    case FloorPlace::kFree:
    case FloorPlace::kInClearance:
      out.command = planStep(robot, goal, others, walls, limits, params);
      break;
  }
  out.command.velocity = withoutClosing(out.command.velocity, robot.position, limits.radius_m, floor, walls);
  return out;
}

}  // namespace intent::planning
