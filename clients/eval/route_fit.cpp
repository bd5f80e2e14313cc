#include "route_fit.h"

#include <algorithm>
#include <map>
#include <utility>

#include "inference/route_map.h"
#include "intent/data/route_map_json.h"

namespace intent::eval_cli {

using nlohmann::json;

std::vector<std::vector<Vec2>> tracksInTimeOrder(const std::vector<eval::TrajectorySample>& samples) {
  // A file's rows need not be in time order (grouped by id, say): sorted per track here.
  std::map<std::uint64_t, std::vector<const eval::TrajectorySample*>> by_id;
  for (const auto& s : samples) by_id[s.id].push_back(&s);
  std::vector<std::vector<Vec2>> tracks;
  for (auto& [id, track] : by_id) {
    std::stable_sort(track.begin(), track.end(), [](const auto* a, const auto* b) { return a->t_s < b->t_s; });
    std::vector<Vec2>& positions = tracks.emplace_back();
    for (const auto* s : track) positions.push_back(s->position);
  }
  return tracks;
}

json learntRoutes(const std::vector<inference::Goal>& goals, const std::vector<eval::TrajectorySample>& samples,
                  const std::string& trajectories_file, const std::string& goals_file) {
  const std::vector<inference::RouteTrack> tracks = tracksInTimeOrder(samples);
  const inference::RouteMap routes(goals, tracks);
  json out = data::routeMapJson(routes);
  out["learnt_from"] = {{"trajectories", trajectories_file},
                        {"goals", goals_file},
                        {"tracks", tracks.size()},
                        {"tracks_counted", routes.tracksCounted()},
                        {"rule",
                         "counts[x, y, heading, goal]: the tracks that walked within smoothing_m of cell (x, y) "
                         "within one heading bin of heading and ended within max_goal_distance_m of the goal "
                         "(their nearest)"}};
  return out;
}

}  // namespace intent::eval_cli
