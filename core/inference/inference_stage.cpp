#include "inference/inference_stage.h"

#include <stdexcept>
#include <utility>

namespace intent::inference {

InferenceStage::InferenceStage(std::vector<Goal> goals, const InferenceParams& inference,
                               const PredictionParams& prediction)
    : inference_(std::move(goals), inference), prediction_(prediction) {}

bool InferenceStage::infer(double stamp_s, std::span<const ObservedAgent> agents, ParallelFor& executor) {
  // GoalInference::update validates before it changes anything, so a refusal loses nothing.
  try {
    inference_.update(stamp_s, agents, executor);
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

bool InferenceStage::predict(ParallelFor& executor) {
  paths_.clear();
  if (!(prediction_.horizon_s > 0.0) || inference_.beliefs().empty()) return true;
  try {
    paths_ = predictPaths(inference_, prediction_, executor);
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

}  // namespace intent::inference
