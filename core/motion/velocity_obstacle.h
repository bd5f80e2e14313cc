#pragma once
// Velocity obstacles in the sense of HRVO (Snape et al., IEEE T-RO 2011): the set of velocities
// of agent j that lead to a collision, as a cone in velocity space.

#include <cstddef>

#include "geometry/vec2.h"
#include "motion/agent.h"

namespace intent::motion {

// A cone {apex + a*side1 + b*side2 : a, b > 0}. side1 is the clockwise leg, side2 the
// counter-clockwise one (unit vectors). A half-plane is the cone with side2 == -side1, whose
// interior lies counter-clockwise of side1.
struct VelocityObstacle {
  Vec2 apex;
  Vec2 side1;
  Vec2 side2;
};

// Strictly inside: a velocity on a leg is allowed.
inline bool contains(const VelocityObstacle& vo, Vec2 velocity) {
  const Vec2 w = velocity - vo.apex;
  return det(vo.side1, w) > 0.0 && det(vo.side2, w) < 0.0;
}

// Distance from a velocity inside the obstacle to its boundary (0 outside): how much the
// velocity would have to change to leave this obstacle alone.
double penetration(const VelocityObstacle& vo, Vec2 velocity);

// What agent j's obstacle for one neighbour k is, before j's goal is known. Only the choice of
// the hybrid apex depends on j's preferred velocity (and so on its goal); everything else is
// computed once per step and shared by every goal tried.
struct NeighbourObstacle {
  Vec2 relative_position;         // p_k - p_j, m
  Vec2 other_preferred_velocity;  // m/s
  Vec2 side1;
  Vec2 side2;
  // Apex when j's preferred velocity relative to k's points counter-clockwise of the line from
  // j to k (j means to pass k with k on its right), and when it does not.
  Vec2 apex_if_ccw;
  Vec2 apex_if_cw;
  bool overlapping;  // discs overlap: a half-plane, same apex either way

  // Whether j's preferred velocity selects apex_if_ccw (overlapping discs: always).
  bool takesCcwApex(Vec2 own_preferred_velocity) const {
    return overlapping || det(relative_position, own_preferred_velocity - other_preferred_velocity) > 0.0;
  }

  VelocityObstacle forPreferredVelocity(Vec2 own_preferred_velocity) const {
    return {takesCcwApex(own_preferred_velocity) ? apex_if_ccw : apex_if_cw, side1, side2};
  }
};

struct AgentKinematics {
  Vec2 position;            // m
  Vec2 velocity;            // m/s
  Vec2 preferred_velocity;  // m/s
  double radius_m;
};

// Obstacle that neighbour `other` induces on agent `self`. uncertainty_offset_mps widens it;
// dt_s sets how fast overlapping discs are pushed apart (half the overlap per step each).
// tie_break_sign decides the push direction for coincident centres (+1 or -1; callers pass the
// sign of the index difference so the two agents push opposite ways).
NeighbourObstacle neighbourObstacle(const AgentKinematics& self, const AgentKinematics& other,
                                    double uncertainty_offset_mps, double dt_s, double tie_break_sign);

// Half-plane obstacle of a wall: forbids closing on the wall's nearest point faster than would
// reach it within wall_time_horizon_s (or, already touching, anything but moving out by the
// whole overlap this step). Walls do not move, so no reciprocity.
VelocityObstacle wallObstacle(Vec2 position, double radius_m, const WallSegment& wall, double wall_time_horizon_s,
                              double uncertainty_offset_mps, double dt_s);

// The point of a wall segment nearest to `point`.
Vec2 closestPointOnWall(Vec2 point, const WallSegment& wall);

// Distance from a point to a wall segment, m.
double distanceToWall(Vec2 point, const WallSegment& wall);

}  // namespace intent::motion
