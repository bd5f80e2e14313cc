#pragma once
// The five ETH/UCY scenes of `intent-eval goals` and `intent-eval paths`, and their goals.

#include <filesystem>
#include <string>
#include <vector>

#include "eval/trajectory.h"
#include "inference/goal_set.h"
#include "inference/route_map.h"

namespace intent::eval_cli {

struct GoalScene {
  std::string name;
  std::string goal_source;  // what the goals are and why
  std::vector<eval::TrajectorySample> samples;
  std::vector<inference::Goal> goals;
  std::vector<std::uint64_t> scored;
  // Where the tracks that are not scored started and ended (the first half's, with discovered goals; none
  // with listed goals, where every track is scored): the history a goal prior may learn from.
  std::vector<Vec2> history_starts, history_ends;
};

// The scene's unscored tracks (positions in time order), for a route map: none with listed goals.
std::vector<inference::RouteTrack> historyTracks(const GoalScene& scene);

// Goals discovered from the endpoints of the trajectories starting in the first half; only the
// second half is scored.
GoalScene withDiscoveredGoals(std::string name, std::vector<eval::TrajectorySample> samples, std::string why);
GoalScene withListedGoals(std::string name, std::vector<eval::TrajectorySample> samples,
                          std::vector<inference::Goal> goals, std::string why);

// eth, hotel, univ, zara01, zara02 under dir (../shared/data/eth_ucy). eth, hotel and the zara
// scenes from their obsmat files (the annotation's own clock, goals in the same frame as
// destinations.txt); univ from sgan_all_data students001 then students003 (one place, two
// recordings; the second one starts 1000 s after the first ends).
std::vector<GoalScene> ethUcyGoalScenes(const std::filesystem::path& dir);

// The five scenes as the trajectory-forecasting benchmark has them: sgan_all_data, 0.4 s per
// 10 frames; univ is students001 and students003 (ids of the second offset by 1e6).
struct PathScene {
  std::string name;
  std::vector<std::vector<eval::TrajectorySample>> recordings;
};
std::vector<PathScene> ethUcyPathScenes(const std::filesystem::path& dir);

}  // namespace intent::eval_cli
