#pragma once
// The velocity an agent would take with nobody else around.

#include "geometry/vec2.h"

namespace intent::motion {

// preferred_speed toward the goal; when the goal is closer than one step at that speed, the
// velocity that lands exactly on it after dt seconds (never overshoots, never oscillates).
inline Vec2 preferredVelocity(Vec2 position, Vec2 goal, double preferred_speed_mps, double dt_s) {
  const Vec2 to_goal = goal - position;
  const double distance = norm(to_goal);
  if (distance == 0.0) return {};
  if (distance <= preferred_speed_mps * dt_s) return to_goal / dt_s;
  return to_goal * (preferred_speed_mps / distance);
}

}  // namespace intent::motion
