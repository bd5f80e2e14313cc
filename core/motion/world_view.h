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

inline void preferredVelocitiesTowardGoals(std::span<const AgentState> agents, double dt_s, std::vector<Vec2>& out) {
  out.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i)
    out[i] = preferredVelocity(agents[i].position, agents[i].goal, agents[i].params.preferred_speed_mps, dt_s);
}

inline void positionsOf(std::span<const AgentState> agents, std::vector<Vec2>& out) {
  out.resize(agents.size());
  for (std::size_t i = 0; i < agents.size(); ++i) out[i] = agents[i].position;
}

// A WorldView together with what it points into, for agents that head to their goals: their
// preferred velocities and the index over their positions. Not copyable or movable, since the
// view points into it. The simulator's step keeps its own reused buffers instead.
class GoalDirectedWorld {
 public:
  GoalDirectedWorld(std::span<const AgentState> agents, std::span<const WallSegment> walls, double dt_s) {
    preferredVelocitiesTowardGoals(agents, dt_s, preferred_);
    std::vector<Vec2> positions;
    positionsOf(agents, positions);
    index_ = KdTree(positions);
    view_ = {agents, preferred_, walls, &index_, dt_s};
  }
  GoalDirectedWorld(const GoalDirectedWorld&) = delete;
  GoalDirectedWorld& operator=(const GoalDirectedWorld&) = delete;

  const WorldView& view() const { return view_; }

 private:
  std::vector<Vec2> preferred_;
  KdTree index_;
  WorldView view_;
};

}  // namespace intent::motion
