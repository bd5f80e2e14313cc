#pragma once
// Proposing goals from observed data: people's tracks end (and begin) where the site's
// destinations are, so clusters of track endpoints are goals.

#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "inference/goal_set.h"

namespace intent::inference {

struct GoalDiscoveryParams {
  double cluster_radius_m = 2.0;       // endpoints nearer than this to a cluster centre join it
  double min_support_fraction = 0.05;  // a cluster needs this share of all endpoints...
  std::size_t min_support = 3;         // ...and at least this many
  double min_goal_radius_m = 1.0;      // goal radius: max(this, 2 x rms spread of the cluster)
  int iterations = 10;                 // centre / membership refinements
};

// Deterministic: the same endpoints in the same order give the same goals, ordered by support
// (largest first, ties by position).
std::vector<Goal> discoverGoals(std::span<const Vec2> endpoints, const GoalDiscoveryParams& params = {});

}  // namespace intent::inference
