#pragma once
// Where everyone will be in the next few seconds: the motion model rolled forward from the last
// update, each agent heading to its most likely goal, all of them avoiding each other (one
// joint HRVO simulation, so predicted paths are mutually consistent). The robot planner plans
// against these.

#include <cstdint>
#include <vector>

#include "inference/goal_inference.h"

namespace intent::inference {

struct PredictionParams {
  double horizon_s = 4.0;  // how far ahead
  double step_s = 0.2;     // spacing of predicted points (and the rollout's time step)
};

struct PredictedPath {
  std::uint64_t id;
  std::vector<Vec2> positions;  // at last stamp + step, + 2 step, ..., + horizon
};

// In the order of inference.beliefs(). Throws std::invalid_argument on bad parameters.
std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params = {});
// The same, each rollout step's decisions on the executor's workers (same result, any count).
std::vector<PredictedPath> predictPaths(const GoalInference& inference, const PredictionParams& params,
                                        ParallelFor& executor);

}  // namespace intent::inference
