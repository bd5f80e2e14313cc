#pragma once
// Where everyone will be in the next few seconds: the motion model rolled forward from the last
// update, all of them avoiding each other (one joint HRVO simulation, so predicted paths are
// mutually consistent). The robot planner plans against these.

#include <cstdint>
#include <vector>

#include "inference/goal_inference.h"

namespace intent::inference {

enum class PathModel {
  // Each walker keeps its observed velocity at first and turns, over turn_time_s, toward the
  // posterior-weighted mean of its unit directions to every goal, at its preferred speed; a goal
  // it reaches keeps the direction it was reached from (people walk on past a goal's centre). A
  // flat posterior's directions cancel and the observed heading holds. (docs/inference.md,
  // "Predicted paths": it beats constant velocity where the rollout below does not.)
  kPosteriorHeading,
  // Each walker heads at once for its most likely goal and stops on it (the rollout before
  // kPosteriorHeading; turn_time_s is not used).
  kMostLikelyGoal,
};

struct PredictionParams {
  double horizon_s = 4.0;  // how far ahead
  double step_s = 0.2;     // spacing of predicted points (and the rollout's time step)
  PathModel model = PathModel::kPosteriorHeading;
  // kPosteriorHeading: at rollout time t the heading is e^(-t/turn_time_s) of the observed
  // velocity plus the rest toward the goals, so people turn gradually. Seconds, > 0; 4 s is what
  // three of the five leave-one-scene-out folds of `intent-eval paths` chose on ETH/UCY (eth's
  // fold 6 s, univ's 3 s; docs/inference.md).
  double turn_time_s = 4.0;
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
