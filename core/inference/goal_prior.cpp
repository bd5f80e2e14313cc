#include "inference/goal_prior.h"

#include <stdexcept>
#include <string>

namespace intent::inference {

namespace {

void check(std::span<const Goal> goals, double max_distance_m, const char* what) {
  if (goals.empty()) throw std::invalid_argument(std::string(what) + ": no goals");
  if (!(max_distance_m > 0.0)) throw std::invalid_argument(std::string(what) + ": max_distance_m must be > 0");
}

}  // namespace

std::vector<double> goalPriorFromEnds(std::span<const Goal> goals, std::span<const Vec2> ends, double max_distance_m) {
  check(goals, max_distance_m, "goalPriorFromEnds");
  std::vector<double> weights(goals.size(), 1.0);
  for (const Vec2& end : ends)
    if (const std::size_t g = nearestGoal(goals, end, max_distance_m); g < goals.size()) weights[g] += 1.0;
  return weights;
}

std::vector<std::vector<double>> goalTransitions(std::span<const Goal> goals, std::span<const Vec2> starts,
                                                 std::span<const Vec2> ends, double max_distance_m) {
  check(goals, max_distance_m, "goalTransitions");
  if (starts.size() != ends.size()) throw std::invalid_argument("goalTransitions: as many starts as ends needed");
  std::vector<std::vector<double>> rows(goals.size(), std::vector<double>(goals.size(), 1.0));
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const std::size_t from = nearestGoal(goals, starts[i], max_distance_m);
    const std::size_t to = nearestGoal(goals, ends[i], max_distance_m);
    if (from < goals.size() && to < goals.size()) rows[from][to] += 1.0;
  }
  return rows;
}

}  // namespace intent::inference
