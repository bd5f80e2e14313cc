#pragma once
// How well goal inference predicts where real pedestrians go: replay a recorded scene through
// GoalInference (everyone present is an agent), and at fixed fractions of each trajectory ask
// whether the most likely goal is the one the person ended at, and how much probability the
// true goal had.

#include <map>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "inference/goal_inference.h"

namespace intent::eval {

struct GoalEvalParams {
  std::vector<double> observed_fractions{0.25, 0.5, 0.75, 0.9};
  double max_goal_distance_m = 6.0;   // trajectories ending farther from every goal are skipped
  std::size_t min_samples = 8;        // shorter trajectories are skipped
  double interaction_distance_m = 2.0;
};

struct Method {
  std::string name;
  inference::InferenceParams params;
};

// The three methods of the evaluation: counterfactual HRVO (defaults), constant velocity (same
// recursion, straight lines at the current speed), and plain Bayes (counterfactual with eps = 0
// and the paper's fixed sigma = 0.5 m/s).
std::vector<Method> standardMethods();

struct Scores {
  std::size_t trajectories = 0;
  std::vector<double> top1;    // per observed fraction: share with the true goal strictly most likely
  std::vector<double> p_true;  // per observed fraction: mean probability of the true goal
};

struct SceneResult {
  std::size_t trajectories = 0;           // scored
  std::size_t skipped_far_from_goal = 0;  // ended farther than max_goal_distance from every goal
  std::size_t skipped_short = 0;          // fewer than min_samples
  std::size_t interacting = 0;            // scored and passing within interaction_distance of someone
  std::map<std::string, Scores> methods;              // all scored trajectories
  std::map<std::string, Scores> interacting_methods;  // the interacting subset
};

// samples: sorted by (t, id). scored(id) says which trajectories count (others are still
// agents). Velocities are causal backward differences, so a person becomes an agent at their
// second sample.
SceneResult evaluateGoals(const std::vector<TrajectorySample>& samples,
                          const std::vector<inference::Goal>& goals,
                          const std::vector<std::uint64_t>& scored_ids,
                          const std::vector<Method>& methods, const GoalEvalParams& params = {});

// Pools scene results, weighting every trajectory equally.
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
