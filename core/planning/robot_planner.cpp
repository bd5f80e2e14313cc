#include "planning/robot_planner.h"

#include "motion/hrvo_decision.h"
#include "motion/kd_tree.h"
#include "motion/preferred_velocity.h"
#include "motion/world_view.h"

namespace intent::planning {

namespace {

Vec2 predictedVelocity(const PlannedAgent& a, double step_s) {
  if (a.predicted.empty() || !(step_s > 0.0)) return a.velocity;
  return (a.predicted.front() - a.position) / step_s;
}

}  // namespace

PlannedCommand planStep(const RobotState& robot, Vec2 goal, std::span<const PlannedAgent> others,
                        std::span<const motion::WallSegment> walls, const RobotLimits& limits,
                        const PlannerParams& params) {
  motion::AgentParams self;
  self.radius_m = limits.radius_m;
  self.preferred_speed_mps = limits.preferred_speed_mps;
  self.max_speed_mps = limits.max_speed_mps;
  self.max_acceleration_mps2 = limits.max_acceleration_mps2;
  self.goal_radius_m = limits.goal_radius_m;
  self.neighbour_distance_m = params.neighbour_distance_m;
  self.max_neighbours = params.max_neighbours;
  self.uncertainty_offset_mps = params.uncertainty_offset_mps;

  std::vector<motion::AgentState> agents;
  std::vector<Vec2> preferred;
  agents.reserve(others.size() + 1);
  preferred.reserve(others.size() + 1);

  const bool reached = norm(goal - robot.position) <= limits.goal_radius_m;
  agents.push_back({robot.position, robot.velocity, goal, self});
  preferred.push_back(
      reached ? Vec2{} : motion::preferredVelocity(robot.position, goal, limits.preferred_speed_mps, params.dt_s));
  for (const PlannedAgent& a : others) {
    motion::AgentParams p;
    p.radius_m = a.radius_m;
    const Vec2 v = predictedVelocity(a, params.prediction_step_s);
    agents.push_back({a.position, v, a.position + v, p});
    preferred.push_back(v);
  }
  std::vector<Vec2> positions;
  motion::positionsOf(agents, positions);
  const motion::KdTree index(positions);
  const motion::WorldView world{agents, preferred, walls, &index, params.dt_s};
  motion::DecisionScratch scratch;
  const motion::Decision d = motion::decide(world, 0, scratch);
  Vec2 v = clampedLength(d.velocity, limits.max_speed_mps);
  return {v, reached, d.collision_free};
}

}  // namespace intent::planning
