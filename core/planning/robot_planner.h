#pragma once
// HRVO planning for one controlled robot: the velocity to command now, toward its current goal,
// with every other agent taken to move along the path goal inference predicts for it (so the
// robot yields to where a person is going, not only to where they are). A neighbour's velocity
// is the first step of its predicted path; without a prediction, its observed velocity.
//
// Pure and stateless: the same inputs give the same command, bit for bit. The robot's own
// state (position, velocity) comes in every call, so nothing stale carries over.

#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "motion/agent.h"

namespace intent::planning {

struct RobotLimits {
  double radius_m = 0.3;               // KUKA YouBot: 0.58 x 0.38 m base, with margin
  double max_speed_mps = 0.6;          // hard cap of any command
  double preferred_speed_mps = 0.5;    // cruising speed toward the goal
  double max_acceleration_mps2 = 1.0;  // cap on |Δv| per second
  double goal_radius_m = 0.15;         // within this distance the goal is reached: command zero
};

struct PlannerParams {
  double dt_s = 0.1;                  // command period (10 Hz)
  double prediction_step_s = 0.2;     // spacing of the predicted paths' points
  double neighbour_distance_m = 6.0;  // agents farther away are ignored
  std::size_t max_neighbours = 10;
  double uncertainty_offset_mps = 0.05;  // margin for tracking noise in people's velocities
  double person_radius_m = 0.3;
};

struct PlannedAgent {
  Vec2 position;                // m, now
  Vec2 velocity;                // m/s, observed
  std::vector<Vec2> predicted;  // m, at now + step, + 2 step, ...; may be empty
  double radius_m = 0.3;
};

struct RobotState {
  Vec2 position;  // m
  Vec2 velocity;  // m/s, as last commanded or measured
};

struct PlannedCommand {
  Vec2 velocity;         // m/s, within the limits
  bool reached = false;  // at the goal: velocity is the deceleration toward zero
  bool collision_free = true;
};

PlannedCommand planStep(const RobotState& robot, Vec2 goal, std::span<const PlannedAgent> others,
                        std::span<const motion::WallSegment> walls, const RobotLimits& limits,
                        const PlannerParams& params = {});

}  // namespace intent::planning
