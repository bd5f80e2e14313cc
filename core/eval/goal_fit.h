#pragma once
// The product's inference parameters fitted by maximum likelihood of the goals people really
// went to, on training scenes only: coordinate search over a few parameters, each on a grid
// in physical units (m/s, seconds, per second), so that a fit made on 2.5 fps data means the
// same at 9 fps. The objective is the mean negative log-likelihood of the true goal over
// every scored trajectory and observed fraction of the training scenes, pooled.

#include <functional>
#include <memory>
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
  // The scene's own unscored history, when it has one (discovered goals): its route map and
  // goal transition prior, which fitRouteEvidence scores with.
  std::shared_ptr<const inference::RouteMap> routes = nullptr;
  std::vector<std::vector<double>> prior_from_goal = {};
};

// route_weight candidates: the exponent of the route share (0: off).
inline constexpr double kRouteWeightCandidates[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0};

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

// Mean NLL of the true goal of the counterfactual method with params over scenes; with_history:
// each scene's own routes and transition prior in place of params' (scenes without are skipped).
double goalNll(std::span<const FitScene> scenes, const inference::InferenceParams& params, const GoalEvalParams& eval,
               bool with_history = false);

// Where the search starts: the defaults, but evidence counted per second (evidence_time_s
// 0.4 s, which weighs one 2.5 fps step as the paper does).
inference::InferenceParams fitStart();

// Coordinate search from start: each parameter in turn set to its best candidate, `passes`
// times over the list.
FitResult fitInferenceParams(std::span<const FitScene> scenes, const GoalEvalParams& eval,
                             const inference::InferenceParams& start, int passes = 1);

// How much a site's route map counts (InferenceParams::route_weight), the rest of params
// as given: the candidate with the lowest mean NLL. With params.learn_from_tracks, on every
// scene (each learns its own as it is replayed); otherwise on the scenes that have a history,
// each with its own map and transition prior, and 0 (off) when none has.
struct RouteFit {
  double route_weight = 0.0;
  double nll = 0.0;
  std::vector<std::string> trained_on;
  std::vector<std::pair<double, double>> tried;  // (candidate, NLL)
};
RouteFit fitRouteEvidence(std::span<const FitScene> scenes, const GoalEvalParams& eval,
                          const inference::InferenceParams& params,
                          std::span<const double> candidates = kRouteWeightCandidates);

}  // namespace intent::eval
