#pragma once
// What the HRVO motion model knows about one agent: its fixed parameters and its state.

#include <cstddef>
#include <limits>

#include "geometry/vec2.h"

namespace intent::motion {

// Per-agent parameters of the motion model. Defaults describe an adult pedestrian walking at a
// comfortable pace (typical figures from crowd-simulation literature); scenarios and fitted
// tracks override them.
struct AgentParams {
  double radius_m = 0.3;             // disc the agent occupies
  double preferred_speed_mps = 1.3;  // speed it walks at toward its goal
  double max_speed_mps = 2.0;        // hard cap on any chosen velocity
  // Cap on |Δv| per second. Infinity means the new velocity is taken at once.
  double max_acceleration_mps2 = 4.0;
  double goal_radius_m = 0.5;          // within this distance the goal counts as reached
  double neighbour_distance_m = 10.0;  // agents and walls farther than this are ignored
  std::size_t max_neighbours = 10;     // nearest agents considered per step
  // Widens every velocity obstacle by this speed, a margin for sensing noise (0 = exact HRVO).
  double uncertainty_offset_mps = 0.0;
  // A wall may not be reached sooner than this along its normal (velocity-space truncation of
  // the wall's obstacle; HRVO itself has no walls).
  double wall_time_horizon_s = 2.0;
};

// Dynamic state of one agent at a stamp.
struct AgentState {
  Vec2 position;  // m, world frame
  Vec2 velocity;  // m/s, velocity during the last step
  Vec2 goal;      // m, where it is heading
  AgentParams params;
};

// Straight-line walls: the agent's disc may not cross the segment a-b.
struct WallSegment {
  Vec2 a;  // m
  Vec2 b;  // m
};

inline constexpr double kUnlimited = std::numeric_limits<double>::infinity();

}  // namespace intent::motion
