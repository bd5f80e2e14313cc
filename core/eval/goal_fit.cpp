#include "eval/goal_fit.h"

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace intent::eval {

namespace {

// A parameter that is one double member of InferenceParams, written and read as it is.
FitParameter plain(std::string name, std::vector<double> candidates, double inference::InferenceParams::*member) {
  return {std::move(name), std::move(candidates), [member](inference::InferenceParams& p, double v) { p.*member = v; },
          [member](const inference::InferenceParams& p) { return p.*member; }};
}

}  // namespace

std::vector<FitParameter> fittedParameters() {
  using P = inference::InferenceParams;
  std::vector<FitParameter> out;
  // 0: the per-track fitted noise of MotionFit; otherwise one sigma for everyone, m/s per axis.
  out.push_back({"velocity_sigma_mps",
                 {0.0, 0.3, 0.5, 0.7, 1.0, 1.4},
                 [](P& p, double v) {
                   p.fit_velocity_noise = v == 0.0;
                   if (v > 0.0) p.fixed_velocity_sigma_mps = v;
                 },
                 [](const P& p) { return p.fit_velocity_noise ? 0.0 : p.fixed_velocity_sigma_mps; }});
  out.push_back(plain("evidence_time_s", {0.4, 0.8, 1.6}, &P::evidence_time_s));
  out.push_back(plain("outlier_weight", {0.0, 0.1, 0.3, 0.5}, &P::outlier_weight));
  out.push_back(plain("goal_switch_rate_per_s", {0.0, 0.03, 0.1, 0.3, 1.0}, &P::goal_switch_rate_per_s));
  out.push_back(plain("obstacle_horizon_s", {0.0, 1.0, 2.0, 4.0}, &P::obstacle_horizon_s));
  out.push_back(plain("cone_horizon_s", {0.0, 1.0, 2.0, 3.0, 5.0}, &P::cone_horizon_s));
  out.push_back(plain("companion_distance_m", {0.0, 1.0, 1.5, 2.5}, &P::companion_distance_m));
  out.push_back({"preferred_speed_from_observed",
                 {0.0, 1.0},
                 [](P& p, double v) { p.preferred_speed_from_observed = v != 0.0; },
                 [](const P& p) { return p.preferred_speed_from_observed ? 1.0 : 0.0; }});
  return out;
}

double goalNll(std::span<const FitScene> scenes, const inference::InferenceParams& params, const GoalEvalParams& eval,
               bool with_history) {
  std::vector<Method> method{{"counterfactual", params}};
  double nll = 0.0;
  std::size_t count = 0;
  for (const FitScene& s : scenes) {
    if (with_history) {
      if (!s.routes) continue;
      method[0].params.routes = s.routes;
      method[0].params.prior_from_goal = s.prior_from_goal;
    }
    const SceneResult r = evaluateGoals(*s.samples, *s.goals, *s.scored, method, eval);
    for (const FractionScores& f : r.methods.at("counterfactual").at) {
      nll += f.nll;
      count += f.count;
    }
  }
  return count == 0 ? 0.0 : nll / static_cast<double>(count);
}

inference::InferenceParams fitStart() {
  inference::InferenceParams p;
  p.evidence_time_s = 0.4;  // one 2.5 fps step: per-update weighting there, physical everywhere
  return p;
}

FitResult fitInferenceParams(std::span<const FitScene> scenes, const GoalEvalParams& eval,
                             const inference::InferenceParams& start, int passes) {
  FitResult fit;
  fit.params = start;
  for (const FitScene& s : scenes) fit.trained_on.push_back(s.name);
  fit.nll = goalNll(scenes, fit.params, eval);
  ++fit.evaluations;
  const auto parameters = fittedParameters();
  for (int pass = 0; pass < passes; ++pass)
    for (const FitParameter& parameter : parameters) {
      const double current = parameter.get(fit.params);
      for (double v : parameter.candidates) {
        if (v == current) continue;
        inference::InferenceParams trial = fit.params;
        parameter.set(trial, v);
        const double nll = goalNll(scenes, trial, eval);
        ++fit.evaluations;
        if (nll < fit.nll) {
          fit.nll = nll;
          fit.params = trial;
        }
      }
    }
  return fit;
}

RouteFit fitRouteEvidence(std::span<const FitScene> scenes, const GoalEvalParams& eval,
                          const inference::InferenceParams& params, std::span<const double> candidates) {
  RouteFit fit;
  // A site that learns as it runs has a history in every scene; otherwise only scenes with one.
  const bool with_history = !params.learn_from_tracks;
  for (const FitScene& s : scenes)
    if (!with_history || s.routes) fit.trained_on.push_back(s.name);
  if (fit.trained_on.empty()) return fit;
  fit.nll = std::numeric_limits<double>::infinity();
  for (double v : candidates) {
    inference::InferenceParams trial = params;
    trial.route_weight = v;
    const double nll = goalNll(scenes, trial, eval, with_history);
    fit.tried.emplace_back(v, nll);
    if (nll < fit.nll) {
      fit.nll = nll;
      fit.route_weight = v;
    }
  }
  return fit;
}

}  // namespace intent::eval
