#include "metrics/nearest_pairs.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intent::metrics {

std::vector<NearestPair> greedyNearestPairs(const std::vector<Vec2>& truth, const std::vector<Vec2>& hypotheses,
                                            const NearestPairsParams& params) {
  if (!std::isfinite(params.gate_m) || !(params.gate_m > 0.0))
    throw std::invalid_argument("NearestPairsParams.gate_m must be finite and > 0");
  const double gate_sq = params.gate_m * params.gate_m;
  std::vector<NearestPair> candidates;
  for (std::size_t t = 0; t < truth.size(); ++t)
    for (std::size_t h = 0; h < hypotheses.size(); ++h) {
      const double d2 = normSq(hypotheses[h] - truth[t]);
      if (d2 <= gate_sq) candidates.push_back({t, h, d2});
    }
  std::sort(candidates.begin(), candidates.end(), [](const NearestPair& x, const NearestPair& y) {
    if (x.distance_sq_m2 != y.distance_sq_m2) return x.distance_sq_m2 < y.distance_sq_m2;
    return x.truth != y.truth ? x.truth < y.truth : x.hypothesis < y.hypothesis;
  });
  std::vector<bool> truth_used(truth.size(), false), hypothesis_used(hypotheses.size(), false);
  std::vector<NearestPair> pairs;
  for (const NearestPair& p : candidates) {
    if (truth_used[p.truth] || hypothesis_used[p.hypothesis]) continue;
    truth_used[p.truth] = hypothesis_used[p.hypothesis] = true;
    pairs.push_back(p);
  }
  return pairs;
}

InstantGoalAccuracy measureGoalAccuracy(const std::vector<GoalLabelledPoint>& truth,
                                        const std::vector<GoalLabelledPoint>& agents,
                                        const NearestPairsParams& params) {
  std::vector<Vec2> truth_at, agent_at;
  for (const auto& t : truth) truth_at.push_back(t.position_m);
  for (const auto& a : agents) agent_at.push_back(a.position_m);
  InstantGoalAccuracy acc;
  acc.truth = truth.size();
  double error_sum = 0.0;
  for (const NearestPair& p : greedyNearestPairs(truth_at, agent_at, params)) {
    ++acc.matched;
    error_sum += std::sqrt(p.distance_sq_m2);
    if (agents[p.hypothesis].goal_id == truth[p.truth].goal_id) ++acc.goal_hits;
  }
  if (acc.matched) {
    acc.mean_position_error_m = error_sum / static_cast<double>(acc.matched);
    acc.goal_accuracy = static_cast<double>(acc.goal_hits) / static_cast<double>(acc.matched);
  }
  return acc;
}

}  // namespace intent::metrics
