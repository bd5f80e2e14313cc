#pragma once
// A prior over a site's goals from its own history: how often the people seen before ended
// their tracks at each goal. The evidence a live site has before a person has taken a step, which
// neither the paper's uniform prior nor constant velocity uses (docs/inference.md).

#include <span>
#include <vector>

#include "inference/goal_set.h"

namespace intent::inference {

// One weight per goal, in goal order: 1 + the number of `ends` (where earlier tracks ended)
// nearest that goal and within max_distance_m of it (Laplace's rule: a goal nobody went to yet
// keeps some weight). For InferenceParams::initial_prior; GoalInference normalises it. Throws
// std::invalid_argument for no goals or a max_distance_m that is not positive.
std::vector<double> goalPriorFromEnds(std::span<const Goal> goals, std::span<const Vec2> ends, double max_distance_m);

// Where people went from each goal: row h counts, per goal g, 1 + the earlier tracks that started
// nearest h and ended nearest g (both within max_distance_m). For InferenceParams::prior_from_goal.
// starts[i] and ends[i] are one track's; throws std::invalid_argument when their sizes differ,
// for no goals, or a max_distance_m that is not positive.
std::vector<std::vector<double>> goalTransitions(std::span<const Goal> goals, std::span<const Vec2> starts,
                                                 std::span<const Vec2> ends, double max_distance_m);

}  // namespace intent::inference
