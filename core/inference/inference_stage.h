#pragma once
// One inference tick as intentd runs it and `intent-eval paths` replays it: everyone observed
// now updates the goal posteriors, then the predicted paths are rolled out from them. The one
// place the tick's rules live (what a refused update leaves, when there are no paths), so the
// served path is the measured path (server/pipeline/inference_tick.cpp, core/eval/path_evaluation).
//
//   InferenceStage stage(goals, inference_params, prediction_params);
//   stage.infer(stamp_s, agents, executor);   // false: refused, the last beliefs stand
//   stage.predict(executor);                  // stage.paths(): in the order of the beliefs

#include <cstdint>
#include <span>
#include <vector>

#include "inference/goal_inference.h"
#include "inference/prediction.h"

namespace intent::inference {

class InferenceStage {
 public:
  // prediction.horizon_s 0: no paths. Throws std::invalid_argument for a bad goal set or
  // inference parameters (GoalInference's constructor).
  InferenceStage(std::vector<Goal> goals, const InferenceParams& inference, const PredictionParams& prediction);

  // The posteriors' update at stamp_s. A refusal (a stamp not advancing, a duplicate id, a
  // non-finite value: std::invalid_argument) leaves the last beliefs as they were and returns
  // false; the caller counts it.
  bool infer(double stamp_s, std::span<const ObservedAgent> agents, ParallelFor& executor);
  // The paths from the last beliefs: none without a horizon or beliefs. A refusal (bad
  // prediction parameters) leaves no paths and returns false.
  bool predict(ParallelFor& executor);

  const GoalInference& inference() const { return inference_; }
  const PredictionParams& prediction() const { return prediction_; }
  std::span<const PredictedPath> paths() const { return paths_; }

 private:
  GoalInference inference_;
  PredictionParams prediction_;
  std::vector<PredictedPath> paths_;
};

}  // namespace intent::inference
