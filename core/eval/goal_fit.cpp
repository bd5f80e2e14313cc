#include "eval/goal_fit.h"

#include <limits>

namespace intent::eval {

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
  out.push_back({"evidence_time_s",
                 {0.4, 0.8, 1.6},
                 [](P& p, double v) { p.evidence_time_s = v; },
                 [](const P& p) { return p.evidence_time_s; }});
  out.push_back({"outlier_weight",
                 {0.0, 0.1, 0.3, 0.5},
                 [](P& p, double v) { p.outlier_weight = v; },
                 [](const P& p) { return p.outlier_weight; }});
  out.push_back({"goal_switch_rate_per_s",
                 {0.0, 0.03, 0.1, 0.3, 1.0},
                 [](P& p, double v) { p.goal_switch_rate_per_s = v; },
                 [](const P& p) { return p.goal_switch_rate_per_s; }});
  out.push_back({"obstacle_horizon_s",
                 {0.0, 1.0, 2.0, 4.0},
                 [](P& p, double v) { p.obstacle_horizon_s = v; },
                 [](const P& p) { return p.obstacle_horizon_s; }});
  out.push_back({"cone_horizon_s",
                 {0.0, 1.0, 2.0, 3.0, 5.0},
                 [](P& p, double v) { p.cone_horizon_s = v; },
                 [](const P& p) { return p.cone_horizon_s; }});
  out.push_back({"companion_distance_m",
                 {0.0, 1.0, 1.5, 2.5},
                 [](P& p, double v) { p.companion_distance_m = v; },
                 [](const P& p) { return p.companion_distance_m; }});
  out.push_back({"preferred_speed_from_observed",
                 {0.0, 1.0},
                 [](P& p, double v) { p.preferred_speed_from_observed = v != 0.0; },
                 [](const P& p) { return p.preferred_speed_from_observed ? 1.0 : 0.0; }});
  return out;
}

double goalNll(std::span<const FitScene> scenes, const inference::InferenceParams& params, const GoalEvalParams& eval) {
  const std::vector<Method> method{{"counterfactual", params}};
  double nll = 0.0;
  std::size_t count = 0;
  for (const FitScene& s : scenes) {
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

}  // namespace intent::eval
