#pragma once
// Everything one HRVO decision reads: the state of all agents at a stamp, their preferred
// velocities, the walls, and a spatial index over positions. A view over the caller's arrays
// (which must outlive it); building it is the caller's job, once per stamp.

#include <cstddef>
#include <span>
#include <vector>

#include "motion/agent.h"
#include "motion/kd_tree.h"
#include "motion/preferred_velocity.h"

namespace intent::motion {

struct WorldView {
  std::span<const AgentState> agents;
  // The velocity each agent would take alone. For simulated agents, toward their goals; for
  // observed people whose goals are unknown, whatever the caller believes (e.g. their observed
  // velocity).
  std::span<const Vec2> preferred_velocities;
  std::span<const WallSegment> walls;
  const KdTree* index = nullptr;  // built over agents[i].position, same order
  double dt_s = 0.1;              // step length, s
};

inline void preferredVelocitiesTowardGoals(std::span<const AgentState> agents, double dt_s,
                                           std::vector<Vec2>& out) {
  out.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i)
    out[i] = preferredVelocity(agents[i].position, agents[i].goal,
                               agents[i].params.preferred_speed_mps, dt_s);
}

inline void positionsOf(std::span<const AgentState> agents, std::vector<Vec2>& out) {
  out.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) out[i] = agents[i].position;
}

}  // namespace intent::motion
