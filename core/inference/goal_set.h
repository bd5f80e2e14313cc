#pragma once
// Candidate goals: where agents might be heading.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec2.h"

namespace intent::inference {

struct Goal {
  int id = 0;
  std::string name;
  Vec2 position;          // m
  double radius_m = 1.0;  // inside this distance the goal counts as reached
};

// An axis-aligned region of the floor, m.
struct Region {
  Vec2 min;
  Vec2 max;
};

struct GoalGridParams {
  double spacing_x_m = 1.0;  // the paper's sampling: 1 m by 0.5 m
  double spacing_y_m = 0.5;
  double radius_m = 0.25;  // each sampled goal's own radius
};

// Goals on a regular grid covering region (both ends included), ids 0.., names "grid x,y".
// Throws std::invalid_argument for a non-positive spacing or an empty region.
std::vector<Goal> sampledGoalGrid(const Region& region, const GoalGridParams& params = {});

// Throws std::invalid_argument naming the first goal with a duplicate id, a non-finite position
// or a non-positive radius.
void validateGoals(const std::vector<Goal>& goals);

// The index of the goal nearest p (the first of equals), or goals.size() when there are none or
// it is farther than max_distance_m.
std::size_t nearestGoal(std::span<const Goal> goals, Vec2 p, double max_distance_m);

}  // namespace intent::inference
