#pragma once
// A crowd stepped by HRVO: agents with goals, walls, one step() at a time. Modelled on RVO2's
// RVOSimulator: a small surface, doStep()-style use, internals private.
//
// Each step is two-phase: every agent decides from the same snapshot of the crowd, then all
// move. So the result is independent of agent order and of how the work is split across
// threads, bit for bit.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "common/parallel_for.h"
#include "motion/hrvo_decision.h"

namespace intent::motion {

struct SimulatorParams {
  double time_step_s = 0.1;                            // length of one step
  SelectionMethod selection = SelectionMethod::kFast;  // kExhaustive: reference search
};

class HrvoSimulator {
 public:
  explicit HrvoSimulator(SimulatorParams params = {});

  // Returns the new agent's index. Starts at rest unless state.velocity says otherwise.
  std::size_t addAgent(const AgentState& state);
  void addWall(const WallSegment& wall);
  void setGoal(std::size_t agent, Vec2 goal);
  // An agent driven from outside (a robot following its own planner and base) moves with this
  // velocity at every step instead of deciding; the others see it like any neighbour. nullopt
  // hands it back to HRVO. Throws std::out_of_range for a bad index, std::invalid_argument
  // for a non-finite velocity.
  void setDrivenVelocity(std::size_t agent, std::optional<Vec2> velocity);

  // Advances time by one step, serially or across the executor's workers (same result).
  void step();
  void step(ParallelFor& executor);

  // The counterfactual query on the current state: the velocity `agent` would choose in the next
  // step if its goal were goals[g], everyone else unchanged. Does not step the simulation.
  std::vector<Decision> counterfactualVelocities(std::size_t agent, std::span<const Vec2> goals) const;

  std::size_t agentCount() const { return agents_.size(); }
  const AgentState& agent(std::size_t i) const { return agents_[i]; }
  std::span<const AgentState> agents() const { return agents_; }
  std::span<const WallSegment> walls() const { return walls_; }
  bool reachedGoal(std::size_t i) const;
  bool allReachedGoals() const;
  // Agents whose last decision found no collision-free velocity.
  std::size_t boxedInCount() const { return boxed_in_; }

  double timeStep() const { return params_.time_step_s; }
  double time() const { return static_cast<double>(steps_) * params_.time_step_s; }
  std::size_t stepCount() const { return steps_; }

 private:
  SimulatorParams params_;
  std::vector<AgentState> agents_;
  std::vector<WallSegment> walls_;
  std::size_t steps_ = 0;
  std::size_t boxed_in_ = 0;

  // Per-step buffers, reused to keep step() allocation-free; they hold no state between steps.
  std::vector<Vec2> positions_;
  std::vector<Vec2> preferred_;
  std::vector<Decision> decisions_;
  std::vector<std::optional<Vec2>> driven_;  // per agent: a velocity from outside, or HRVO decides
  std::vector<DecisionScratch> scratch_;
};

}  // namespace intent::motion
