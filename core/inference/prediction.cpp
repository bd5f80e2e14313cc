#include "inference/prediction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motion/hrvo_simulator.h"

namespace intent::inference {

namespace {

// How far ahead of a walker its steering point lies: far enough that the simulator's preferred
// velocity is the steering direction at the walker's preferred speed for the whole horizon.
constexpr double kSteerDistanceM = 1e4;

// One walker's steering through a kPosteriorHeading rollout.
struct Steering {
  Vec2 observed;  // velocity at the last update, m/s
  std::span<const double> posterior;
  std::vector<Vec2> toward;  // per goal, the last unit direction toward it
  std::vector<char> passed;  // per goal, reached during the rollout: its direction is kept
};

// The point the simulator heads walker a to at rollout time t_s: far along
// e^(-t/τ)·observed + (1 − e^(-t/τ))·preferred speed·Σ_g p_g·(unit direction to g).
Vec2 steeringPoint(Steering& s, std::span<const Goal> goals, const motion::AgentState& a, double t_s,
                   const PredictionParams& p) {
  Vec2 mean{0.0, 0.0};
  const double reach = std::max(a.params.goal_radius_m, a.params.preferred_speed_mps * p.step_s);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Vec2 to_goal = goals[g].position - a.position;
    const double distance = norm(to_goal);
    if (distance <= reach) s.passed[g] = 1;
    if (!s.passed[g] && distance > 0.0) s.toward[g] = to_goal / distance;
    mean += s.toward[g] * s.posterior[g];
  }
  const double keep = std::exp(-t_s / p.turn_time_s);
  const Vec2 heading = s.observed * keep + mean * (a.params.preferred_speed_mps * (1.0 - keep));
  const double length = norm(heading);
  if (length == 0.0) return a.position;  // no heading at all: stand
  return a.position + heading * (kSteerDistanceM / length);
}

}  // namespace

std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params) {
  SerialFor serial;
  return predictPaths(inference, params, serial);
}

std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params,
                                        ParallelFor& executor) {
  if (!(params.step_s > 0.0) || !(params.horizon_s >= params.step_s) ||
      (params.model == PathModel::kPosteriorHeading &&
       !(params.turn_time_s > 0.0 && std::isfinite(params.turn_time_s))))
    throw std::invalid_argument("PredictionParams: need step_s > 0, horizon_s >= step_s and a finite turn_time_s > 0");
  motion::HrvoSimulator sim({params.step_s});
  const auto agents = inference.modelAgents();
  const auto beliefs = inference.beliefs();
  const auto goals = inference.goals();
  const bool steer = params.model == PathModel::kPosteriorHeading;
  std::vector<Steering> steering;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    sim.addAgent(agents[i]);
    if (steer)
      steering.push_back({agents[i].velocity, beliefs[i].posterior, std::vector<Vec2>(goals.size(), Vec2{0.0, 0.0}),
                          std::vector<char>(goals.size(), 0)});
  }
  const auto steps = static_cast<std::size_t>(std::floor(params.horizon_s / params.step_s + 1e-9));
  std::vector<PredictedPath> paths;
  paths.reserve(beliefs.size());
  for (const AgentBelief& b : beliefs) {
    paths.push_back({b.id, {}});
    paths.back().positions.reserve(steps);
  }
  for (std::size_t s = 0; s < steps; ++s) {
    const double t = static_cast<double>(s) * params.step_s;
    for (std::size_t i = 0; i < steering.size(); ++i)
      sim.setGoal(i, steeringPoint(steering[i], goals, sim.agent(i), t, params));
    sim.step(executor);
    for (std::size_t i = 0; i < paths.size(); ++i) paths[i].positions.push_back(sim.agent(i).position);
  }
  return paths;
}

}  // namespace intent::inference
