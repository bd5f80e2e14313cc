#pragma once
// How well goal inference predicts where real pedestrians go: replay a recorded scene through
// GoalInference (everyone present is an agent), and at fixed fractions of each trajectory score
// the posterior against the goal the person ended at (eval/goal_scores.h).

#include <map>
#include <string>
#include <vector>

#include "eval/goal_scores.h"
#include "eval/trajectory.h"
#include "inference/goal_inference.h"

namespace intent::eval {

struct GoalEvalParams {
  std::vector<double> observed_fractions{0.25, 0.5, 0.75, 0.9};
  double max_goal_distance_m = 6.0;  // trajectories ending farther from every goal are skipped
  std::size_t min_samples = 8;       // shorter trajectories are skipped
  // Interacting at a fraction: during the observed part, someone's constant-velocity closest
  // approach comes under interaction_distance_m within interaction_horizon_s.
  double interaction_distance_m = 1.0;
  double interaction_horizon_s = 4.0;
  // Keep every scored trajectory's posterior at each fraction in SceneResult::posteriors
  // (intent-eval goals --posteriors, tests/golden); off, only the sums are kept.
  bool keep_posteriors = false;
};

struct Method {
  std::string name;
  inference::InferenceParams params;
};

// The methods of the evaluation, given the product's parameters (fitted, or the defaults):
//   counterfactual     the product: HRVO counterfactual with `product`;
//   constant_velocity  the same recursion and likelihood, straight lines at the current speed;
//   plain_bayes        the counterfactual with eps = 0 and the paper's fixed sigma = 0.5 m/s;
//   paper              the paper's literal algorithm: copy the crowd and step it per (agent,
//                      goal), eps = 0, sigma = 0.5 m/s, no restart at goals.
std::vector<Method> standardMethods(const inference::InferenceParams& product = {});
// The paper's literal algorithm's parameters (the `paper` method).
inference::InferenceParams paperParams();

// One scored trajectory's posteriors over the goals, one per observed fraction.
struct TrajectoryPosteriors {
  std::uint64_t id = 0;
  std::size_t true_goal = 0;                   // index into the goals
  std::vector<bool> interacting;               // per fraction
  std::vector<std::vector<double>> posterior;  // per fraction, per goal
};

struct SceneResult {
  std::size_t trajectories = 0;                       // scored
  std::size_t skipped_far_from_goal = 0;              // ended farther than max_goal_distance from every goal
  std::size_t skipped_short = 0;                      // fewer than min_samples
  std::vector<std::size_t> interacting;               // per fraction: scored and interacting by then
  std::map<std::string, Scores> methods;              // all scored trajectories
  std::map<std::string, Scores> interacting_methods;  // the interacting subset, per fraction
  // Per method, in id order; filled only with GoalEvalParams::keep_posteriors, not pooled.
  std::map<std::string, std::vector<TrajectoryPosteriors>> posteriors;
};

// samples: sorted by (t, id). scored_ids says which trajectories count (others are still
// agents). Velocities are causal backward differences, so a person becomes an agent at their
// second sample.
SceneResult evaluateGoals(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                          const std::vector<std::uint64_t>& scored_ids, const std::vector<Method>& methods,
                          const GoalEvalParams& params = {});

// Pools scene results by adding their sums (every trajectory weighs the same).
SceneResult pool(const std::vector<SceneResult>& scenes);

// Split for goals discovered from data: trajectories starting before the median start time
// (discovery half) and the rest (evaluation half), and the endpoints of the discovery half.
struct DiscoverySplit {
  std::vector<Vec2> endpoints;          // first and last point of each discovery trajectory
  std::vector<std::uint64_t> evaluate;  // ids of the evaluation half
};
DiscoverySplit splitForDiscovery(const std::vector<TrajectorySample>& samples);

std::vector<std::uint64_t> allIds(const std::vector<TrajectorySample>& samples);

}  // namespace intent::eval
