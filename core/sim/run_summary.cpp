#include "sim/run_summary.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "motion/kd_tree.h"
#include "motion/world_view.h"

namespace intent::sim {

SeparationStats separation(const motion::HrvoSimulator& sim) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SeparationStats stats{kInf, 0.0, kInf};
  std::vector<Vec2> positions;
  motion::positionsOf(sim.agents(), positions);
  const motion::KdTree index(positions);
  std::vector<motion::NeighbourHit> hits;
  for (std::size_t i = 0; i < sim.agentCount(); ++i) {
    index.nearest(positions[i], i, kInf, 1, hits);
    if (hits.empty()) continue;
    const double distance = std::sqrt(hits.front().distance_sq);
    const double sum_radii = sim.agent(i).params.radius_m + sim.agent(hits.front().index).params.radius_m;
    if (distance < stats.min_separation_m) {
      stats.min_separation_m = distance;
      stats.sum_radii_m = sum_radii;
    }
    stats.min_clearance_m = std::min(stats.min_clearance_m, distance - sum_radii);
  }
  return stats;
}

RunSummary runToEnd(motion::HrvoSimulator& sim, std::size_t max_steps, ParallelFor& executor) {
  RunSummary summary;
  summary.worst = separation(sim);
  while (!sim.allReachedGoals() && summary.steps < max_steps) {
    sim.step(executor);
    ++summary.steps;
    summary.boxed_in_decisions += sim.boxedInCount();
    const SeparationStats now = separation(sim);
    if (now.min_separation_m < summary.worst.min_separation_m) {
      summary.worst.min_separation_m = now.min_separation_m;
      summary.worst.sum_radii_m = now.sum_radii_m;
    }
    summary.worst.min_clearance_m = std::min(summary.worst.min_clearance_m, now.min_clearance_m);
  }
  summary.all_reached = sim.allReachedGoals();
  return summary;
}

std::size_t defaultStepBudget(const motion::HrvoSimulator& sim) {
  double longest_steps = 0.0;
  for (const motion::AgentState& a : sim.agents()) {
    const double speed = std::max(a.params.preferred_speed_mps, 1e-3);
    longest_steps = std::max(longest_steps, norm(a.goal - a.position) / (speed * sim.timeStep()));
  }
  return static_cast<std::size_t>(10.0 * longest_steps) + 1000;
}

}  // namespace intent::sim
