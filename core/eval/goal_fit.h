#pragma once
// The product's inference parameters fitted by maximum likelihood of the goals people really
// went to, on training scenes only: coordinate search over a few parameters, each on a grid
// in physical units (m/s, seconds, per second), so that a fit made on 2.5 fps data means the
// same at 9 fps. The objective is the mean negative log-likelihood of the true goal over
// every scored trajectory and observed fraction of the training scenes, pooled.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "eval/goal_evaluation.h"

namespace intent::eval {

struct FitScene {
  std::string name;
  const std::vector<TrajectorySample>* samples;
  const std::vector<inference::Goal>* goals;
  const std::vector<std::uint64_t>* scored;
};

struct FitParameter {
  std::string name;                // as in the params file
  std::vector<double> candidates;  // tried in order; ties keep the earlier value
  std::function<void(inference::InferenceParams&, double)> set;
  std::function<double(const inference::InferenceParams&)> get;
};

// The parameters kept (docs/inference.md says what each earned).
std::vector<FitParameter> fittedParameters();

struct FitResult {
  inference::InferenceParams params;
  double nll = 0.0;             // the objective at params
  std::size_t evaluations = 0;  // objective evaluations made
  std::vector<std::string> trained_on;
};

// Mean NLL of the true goal of the counterfactual method with params over scenes.
double goalNll(std::span<const FitScene> scenes, const inference::InferenceParams& params, const GoalEvalParams& eval);

// Where the search starts: the defaults, but evidence counted per second (evidence_time_s
// 0.4 s, which weighs one 2.5 fps step as the paper does).
inference::InferenceParams fitStart();

// Coordinate search from start: each parameter in turn set to its best candidate, `passes`
// times over the list.
FitResult fitInferenceParams(std::span<const FitScene> scenes, const GoalEvalParams& eval,
                             const inference::InferenceParams& start, int passes = 1);

}  // namespace intent::eval
