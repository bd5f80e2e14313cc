#include "inference/prediction.h"

#include <cmath>
#include <stdexcept>

#include "motion/hrvo_simulator.h"

namespace intent::inference {

std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params) {
  SerialFor serial;
  return predictPaths(inference, params, serial);
}

std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params,
                                        ParallelFor& executor) {
  if (!(params.step_s > 0.0) || !(params.horizon_s >= params.step_s))
    throw std::invalid_argument("PredictionParams: need step_s > 0 and horizon_s >= step_s");
  motion::HrvoSimulator sim({params.step_s});
  for (const motion::AgentState& a : inference.modelAgents()) sim.addAgent(a);
  const auto steps = static_cast<std::size_t>(std::floor(params.horizon_s / params.step_s + 1e-9));
  std::vector<PredictedPath> paths;
  paths.reserve(inference.beliefs().size());
  for (const AgentBelief& b : inference.beliefs()) {
    paths.push_back({b.id, {}});
    paths.back().positions.reserve(steps);
  }
  for (std::size_t s = 0; s < steps; ++s) {
    sim.step(executor);
    for (std::size_t i = 0; i < paths.size(); ++i) paths[i].positions.push_back(sim.agent(i).position);
  }
  return paths;
}

}  // namespace intent::inference
