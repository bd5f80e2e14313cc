#pragma once
// How well tracked agents recover a simulated truth at one instant: the demo's live figure
// (GET /v1/health, the stream's "accuracy"). People are paired greedily, the closest pair first,
// within a gate, each person and each agent at most once; a pair is a goal hit when the agent's
// most likely goal is the person's true one. Unlike CLEAR MOT (clear_mot.h, the scored tracking
// figure: identities kept across frames, pairs by minimum total distance) it keeps nothing from
// one instant to the next, and greedy pairs are not always the minimum-total-distance ones.

#include <cstddef>
#include <vector>

#include "geometry/vec2.h"

namespace intent::metrics {

struct NearestPairsParams {
  double gate_m = 0.75;  // a truth and an agent farther apart than this are never paired
};

struct NearestPair {
  std::size_t truth = 0;       // index into the truth
  std::size_t hypothesis = 0;  // index into the hypotheses
  double distance_sq_m2 = 0.0;
};

// The greedy pairs, in the order they were taken: closest first, ties by truth index then
// hypothesis index. Throws std::invalid_argument unless gate_m is finite and > 0.
std::vector<NearestPair> greedyNearestPairs(const std::vector<Vec2>& truth, const std::vector<Vec2>& hypotheses,
                                            const NearestPairsParams& params = {});

struct GoalLabelledPoint {
  Vec2 position_m;
  int goal_id = 0;  // the true goal (truth) or the most likely one (an agent)
};

struct InstantGoalAccuracy {
  std::size_t truth = 0;               // people in the truth
  std::size_t matched = 0;             // paired with an agent
  std::size_t goal_hits = 0;           // pairs whose agent's goal is the person's
  double mean_position_error_m = 0.0;  // over the pairs; 0 without any
  double goal_accuracy = 0.0;          // goal_hits / matched; 0 without any
};

InstantGoalAccuracy measureGoalAccuracy(const std::vector<GoalLabelledPoint>& truth,
                                        const std::vector<GoalLabelledPoint>& agents,
                                        const NearestPairsParams& params = {});

}  // namespace intent::metrics
