#include "inference/goal_prior.h"

#include <stdexcept>

namespace intent::inference {

std::vector<double> goalPriorFromEnds(std::span<const Goal> goals, std::span<const Vec2> ends, double max_distance_m) {
  if (goals.empty()) throw std::invalid_argument("goalPriorFromEnds: no goals");
  if (!(max_distance_m > 0.0)) throw std::invalid_argument("goalPriorFromEnds: max_distance_m must be > 0");
  std::vector<double> weights(goals.size(), 1.0);
  for (const Vec2& end : ends) {
    std::size_t best = 0;
    for (std::size_t g = 1; g < goals.size(); ++g)
      if (normSq(goals[g].position - end) < normSq(goals[best].position - end)) best = g;
    if (norm(goals[best].position - end) <= max_distance_m) weights[best] += 1.0;
  }
  return weights;
}

}  // namespace intent::inference
