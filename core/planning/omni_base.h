#pragma once
// An omnidirectional base (KUKA YouBot's mecanum wheels): it follows a commanded planar
// velocity within its speed cap and acceleration limit. The same model drives
// intent-youbot-sim; the time step comes in, there is no clock here.

#include "geometry/vec2.h"

namespace intent::planning {

struct OmniBaseLimits {
  double max_speed_mps = 0.8;          // YouBot base: 0.8 m/s
  double max_acceleration_mps2 = 1.0;  // per second, |Δv|
};

struct OmniBaseState {
  Vec2 position;  // m
  Vec2 velocity;  // m/s
};

// One step of dt_s toward `command` (clipped to the speed cap), the velocity change limited
// to max_acceleration * dt. A non-finite command is taken as zero: a base never runs on NaN.
inline OmniBaseState stepOmniBase(const OmniBaseState& s, Vec2 command, double dt_s, const OmniBaseLimits& limits) {
  if (!std::isfinite(command.x) || !std::isfinite(command.y)) command = {};
  const Vec2 target = clampedLength(command, limits.max_speed_mps);
  const Vec2 v = s.velocity + clampedLength(target - s.velocity, limits.max_acceleration_mps2 * dt_s);
  return {s.position + v * dt_s, v};
}

}  // namespace intent::planning
