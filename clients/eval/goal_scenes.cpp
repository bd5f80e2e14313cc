#include "goal_scenes.h"

#include <algorithm>
#include <map>
#include <set>

#include "eval/goal_evaluation.h"
#include "inference/goal_discovery.h"
#include "intent/data/trajectories.h"

namespace intent::eval_cli {

GoalScene withDiscoveredGoals(std::string name, std::vector<eval::TrajectorySample> samples, std::string why) {
  const auto split = eval::splitForDiscovery(samples);
  GoalScene s{std::move(name),
              std::move(why),
              std::move(samples),
              inference::discoverGoals(split.endpoints),
              split.evaluate,
              {},
              {}};
  // endpoints holds each first-half track's start and end, in that order.
  for (std::size_t i = 0; i + 1 < split.endpoints.size(); i += 2) {
    s.history_starts.push_back(split.endpoints[i]);
    s.history_ends.push_back(split.endpoints[i + 1]);
  }
  s.goal_source +=
      " (" + std::to_string(s.goals.size()) + " goals from the endpoints of the first half; the second half is scored)";
  return s;
}

std::vector<inference::RouteTrack> historyTracks(const GoalScene& scene) {
  if (scene.history_ends.empty()) return {};
  const std::set<std::uint64_t> scored(scene.scored.begin(), scene.scored.end());
  std::map<std::uint64_t, inference::RouteTrack> tracks;  // samples are in time order
  for (const eval::TrajectorySample& s : scene.samples)
    if (!scored.contains(s.id)) tracks[s.id].push_back(s.position);
  std::vector<inference::RouteTrack> out;
  for (auto& [id, track] : tracks) out.push_back(std::move(track));
  return out;
}

GoalScene withListedGoals(std::string name, std::vector<eval::TrajectorySample> samples,
                          std::vector<inference::Goal> goals, std::string why) {
  auto ids = eval::allIds(samples);
  return {std::move(name), std::move(why), std::move(samples), std::move(goals), std::move(ids), {}, {}};
}

namespace {

// b after a, 1000 s after a's end, its ids offset past a's.
std::vector<eval::TrajectorySample> concatenated(std::vector<eval::TrajectorySample> a,
                                                 const std::vector<eval::TrajectorySample>& b) {
  const double offset = (a.empty() ? 0.0 : a.back().t_s) + 1000.0 - (b.empty() ? 0.0 : b.front().t_s);
  for (auto s : b) {
    s.t_s += offset;
    s.id += 1000000;
    a.push_back(s);
  }
  return a;
}

}  // namespace

std::vector<GoalScene> ethUcyGoalScenes(const std::filesystem::path& dir) {
  namespace d = intent::data;
  const auto obsmat = [&](const char* sub, double s_per_frame) {
    return d::readObsmat((dir / sub / "obsmat.txt").string(), s_per_frame).samples;
  };
  const auto sgan = [&](const char* file) {
    return d::readSganText((dir / "sgan_all_data" / file).string(), 0.04).samples;
  };
  const auto destinations = [&](const char* sub) {
    return d::readDestinations((dir / sub / "destinations.txt").string(), 1.0);
  };
  std::vector<GoalScene> scenes;
  // 2.5 annotated frames per second: 0.4 s per 6 frames in seq_eth, per 10 in the others.
  scenes.push_back(withListedGoals("eth", obsmat("ewap/seq_eth", 0.4 / 6.0), destinations("ewap/seq_eth"),
                                   "destinations.txt (4 points)"));
  scenes.push_back(
      withDiscoveredGoals("hotel", obsmat("ewap/seq_hotel", 0.4 / 10.0),
                          "discovered: destinations.txt lists two points 1e5 m away and a sampled line, not goals"));
  scenes.push_back(withDiscoveredGoals("univ", concatenated(sgan("students001.txt"), sgan("students003.txt")),
                                       "discovered: UCY univ has no destinations file; students001 then students003"));
  scenes.push_back(
      withDiscoveredGoals("zara01", obsmat("ucy_zara01", 0.4 / 10.0),
                          "discovered: destinations.txt is in zara02's frame (track ends cluster 15 m from it)"));
  scenes.push_back(withListedGoals("zara02", obsmat("ucy_zara02", 0.4 / 10.0), destinations("ucy_zara02"),
                                   "destinations.txt (4 points)"));
  return scenes;
}

std::vector<PathScene> ethUcyPathScenes(const std::filesystem::path& dir) {
  const auto sgan = [&](const char* file) {
    return intent::data::readSganText((dir / "sgan_all_data" / file).string(), 0.04).samples;
  };
  std::vector<PathScene> scenes;
  scenes.push_back({"eth", {sgan("biwi_eth.txt")}});
  scenes.push_back({"hotel", {sgan("biwi_hotel.txt")}});
  scenes.push_back({"univ", {sgan("students001.txt"), sgan("students003.txt")}});
  scenes.push_back({"zara01", {sgan("crowds_zara01.txt")}});
  scenes.push_back({"zara02", {sgan("crowds_zara02.txt")}});
  return scenes;
}

}  // namespace intent::eval_cli
