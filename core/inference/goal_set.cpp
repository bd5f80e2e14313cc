#include "inference/goal_set.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace intent::inference {

std::vector<Goal> sampledGoalGrid(const Region& region, const GoalGridParams& params) {
  if (!(params.spacing_x_m > 0.0) || !(params.spacing_y_m > 0.0))
    throw std::invalid_argument("goal grid spacing must be > 0");
  if (!(region.max.x >= region.min.x) || !(region.max.y >= region.min.y))
    throw std::invalid_argument("goal grid region is empty");
  // Counted with a small tolerance so that a region an exact multiple of the spacing wide gets
  // both ends, whatever the rounding of the division.
  const auto nx = static_cast<int>(std::floor((region.max.x - region.min.x) / params.spacing_x_m + 1e-9)) + 1;
  const auto ny = static_cast<int>(std::floor((region.max.y - region.min.y) / params.spacing_y_m + 1e-9)) + 1;
  std::vector<Goal> goals;
  goals.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Goal g;
      g.id = static_cast<int>(goals.size());
      g.name = "grid " + std::to_string(i) + "," + std::to_string(j);
      g.position = {region.min.x + i * params.spacing_x_m, region.min.y + j * params.spacing_y_m};
      g.radius_m = params.radius_m;
      goals.push_back(std::move(g));
    }
  }
  return goals;
}

void validateGoals(const std::vector<Goal>& goals) {
  std::set<int> ids;
  for (const Goal& g : goals) {
    const std::string who = "goal " + std::to_string(g.id) + (g.name.empty() ? "" : " (" + g.name + ")");
    if (!ids.insert(g.id).second) throw std::invalid_argument(who + ": duplicate id");
    if (!std::isfinite(g.position.x) || !std::isfinite(g.position.y))
      throw std::invalid_argument(who + ": position is not finite");
    if (!(g.radius_m > 0.0) || !std::isfinite(g.radius_m)) throw std::invalid_argument(who + ": radius must be > 0");
  }
}

std::size_t nearestGoal(std::span<const Goal> goals, Vec2 p, double max_distance_m) {
  if (goals.empty()) return 0;
  std::size_t best = 0;
  for (std::size_t g = 1; g < goals.size(); ++g)
    if (normSq(goals[g].position - p) < normSq(goals[best].position - p)) best = g;
  return norm(goals[best].position - p) <= max_distance_m ? best : goals.size();
}

}  // namespace intent::inference
