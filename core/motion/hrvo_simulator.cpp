#include "motion/hrvo_simulator.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace intent::motion {

HrvoSimulator::HrvoSimulator(SimulatorParams params) : params_(params) {
  if (!(params_.time_step_s > 0.0))
    throw std::invalid_argument("SimulatorParams.time_step_s must be > 0, got " + std::to_string(params_.time_step_s));
}

std::size_t HrvoSimulator::addAgent(const AgentState& state) {
  const AgentParams& p = state.params;
  const auto bad = [](const char* field, double v) {
    throw std::invalid_argument(std::string("AgentParams.") + field + " out of range: " + std::to_string(v));
  };
  if (!(p.radius_m >= 0.0)) bad("radius_m", p.radius_m);
  if (!(p.preferred_speed_mps >= 0.0)) bad("preferred_speed_mps", p.preferred_speed_mps);
  if (!(p.max_speed_mps >= 0.0)) bad("max_speed_mps", p.max_speed_mps);
  if (!(p.max_acceleration_mps2 > 0.0)) bad("max_acceleration_mps2", p.max_acceleration_mps2);
  if (!(p.goal_radius_m >= 0.0)) bad("goal_radius_m", p.goal_radius_m);
  if (!(p.neighbour_distance_m >= 0.0)) bad("neighbour_distance_m", p.neighbour_distance_m);
  if (!(p.uncertainty_offset_mps >= 0.0)) bad("uncertainty_offset_mps", p.uncertainty_offset_mps);
  if (!(p.wall_time_horizon_s > 0.0)) bad("wall_time_horizon_s", p.wall_time_horizon_s);
  agents_.push_back(state);
  return agents_.size() - 1;
}

void HrvoSimulator::addWall(const WallSegment& wall) { walls_.push_back(wall); }

void HrvoSimulator::setGoal(std::size_t agent, Vec2 goal) { agents_.at(agent).goal = goal; }

void HrvoSimulator::step() {
  SerialFor serial;
  step(serial);
}

void HrvoSimulator::step(ParallelFor& executor) {
  const double dt = params_.time_step_s;
  preferredVelocitiesTowardGoals(agents_, dt, preferred_);
  positionsOf(agents_, positions_);
  const KdTree index(positions_, executor);
  const WorldView world{agents_, preferred_, walls_, &index, dt};

  decisions_.resize(agents_.size());
  if (scratch_.size() < executor.workerCount()) scratch_.resize(executor.workerCount());
  executor.run(agents_.size(), [&](std::size_t worker, std::size_t begin, std::size_t end) {
    DecisionScratch& scratch = scratch_[worker];
    for (std::size_t i = begin; i < end; ++i)
      decisions_[i] =
          i < driven_.size() && driven_[i] ? Decision{*driven_[i], true} : decide(world, i, scratch, params_.selection);
  });

  boxed_in_ = 0;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    agents_[i].velocity = decisions_[i].velocity;
    agents_[i].position += decisions_[i].velocity * dt;
    if (!decisions_[i].collision_free) ++boxed_in_;
  }
  ++steps_;
}

void HrvoSimulator::setDrivenVelocity(std::size_t agent, std::optional<Vec2> velocity) {
  (void)agents_.at(agent);  // throws std::out_of_range on a bad index
  if (velocity && (!std::isfinite(velocity->x) || !std::isfinite(velocity->y)))
    throw std::invalid_argument("HrvoSimulator::setDrivenVelocity: velocity is not finite");
  if (driven_.size() < agents_.size()) driven_.resize(agents_.size());
  driven_[agent] = velocity;
}

std::vector<Decision> HrvoSimulator::counterfactualVelocities(std::size_t agent, std::span<const Vec2> goals) const {
  (void)agents_.at(agent);  // throws std::out_of_range on a bad index
  const GoalDirectedWorld world(agents_, walls_, params_.time_step_s);
  std::vector<Decision> out(goals.size());
  DecisionScratch scratch;
  decideForGoals(world.view(), agent, goals, out, scratch, params_.selection);
  return out;
}

bool HrvoSimulator::reachedGoal(std::size_t i) const {
  const AgentState& a = agents_[i];
  return normSq(a.goal - a.position) <= a.params.goal_radius_m * a.params.goal_radius_m;
}

bool HrvoSimulator::allReachedGoals() const {
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (!reachedGoal(i)) return false;
  return true;
}

}  // namespace intent::motion
