#include "intent/data/route_map_json.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "intent/data/data_file_error.h"
#include "intent/data/goal_prior_json.h"

namespace intent::data {

using nlohmann::json;

namespace {

constexpr const char* kRoutes = "/routes";
// Maps past this many counts (cells x 8 headings x goals, each a double held) are refused before
// they are allocated: 128 MB. A site of 200 x 200 m in 2 m cells with 20 goals needs 1.6 million.
constexpr std::uint64_t kMaxEntries = std::uint64_t{1} << 24;

// A finite number at object[key]; absent: fallback when optional, else an error.
double finiteNumber(const json& object, const std::string& key, double fallback, bool required,
                    const std::string& source) {
  const std::string where = std::string(kRoutes) + "/" + key;
  if (!object.contains(key)) {
    if (required) throw DataFileError(source, 0, where + ": missing (a number)");
    return fallback;
  }
  const json& v = object[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw DataFileError(source, 0, where + ": must be a finite number, got " + v.dump());
  return v.get<double>();
}

// RouteMapParams from the object, each range named by its path (the constructor would refuse
// them too, but without saying where).
inference::RouteMapParams routeParams(const json& routes, const std::string& source) {
  inference::RouteMapParams p;
  const auto at = [&](const char* key, double fallback, bool required, bool zero_allowed, const char* unit) {
    const double v = finiteNumber(routes, key, fallback, required, source);
    if (v < 0.0 || (v == 0.0 && !zero_allowed))
      throw DataFileError(source, 0,
                          std::string(kRoutes) + "/" + key + ": must be " + (zero_allowed ? ">= 0" : "> 0") + unit);
    return v;
  };
  p.cell_m = at("cell_m", p.cell_m, true, false, " (m)");
  p.prior_tracks = at("prior_tracks", p.prior_tracks, true, false, " (tracks)");
  p.smoothing_m = at("smoothing_m", p.smoothing_m, false, true, " (m)");
  p.max_goal_distance_m = at("max_goal_distance_m", p.max_goal_distance_m, false, false, " (m)");
  p.min_step_m = at("min_step_m", p.min_step_m, false, true, " (m)");
  return p;
}

// A non-negative integer below `below`.
std::size_t index(const json& v, std::size_t below, const std::string& where, const std::string& what,
                  const std::string& source) {
  if (below == 0) throw DataFileError(source, 0, where + ": " + what + ": there are none to index");
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || static_cast<std::uint64_t>(v.get<std::int64_t>()) >= below)
    throw DataFileError(
        source, 0,
        where + ": " + what + " must be an integer in 0.." + std::to_string(below - 1) + ", got " + v.dump());
  return static_cast<std::size_t>(v.get<std::int64_t>());
}

inference::RouteMap::Grid routeGrid(const json& routes, const std::string& source) {
  const std::string where = kRoutes;
  if (!routes.contains("origin") || !routes["origin"].is_array() || routes["origin"].size() != 2)
    throw DataFileError(source, 0, where + "/origin: expected [x, y] (m)");
  inference::RouteMap::Grid grid;
  const json& o = routes["origin"];
  for (std::size_t i = 0; i < 2; ++i)
    if (!o[i].is_number() || !std::isfinite(o[i].get<double>()))
      throw DataFileError(source, 0, where + "/origin/" + std::to_string(i) + ": must be a finite number (m)");
  grid.origin = {o[0].get<double>(), o[1].get<double>()};
  if (!routes.contains("size") || !routes["size"].is_array() || routes["size"].size() != 2)
    throw DataFileError(source, 0, where + "/size: expected [nx, ny] (cells)");
  constexpr auto kAny = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
  grid.nx = index(routes["size"][0], kAny, where + "/size/0", "a cell count", source);
  grid.ny = index(routes["size"][1], kAny, where + "/size/1", "a cell count", source);
  return grid;
}

// The counts, each checked against the grid and the goals; a cell, heading and goal given twice
// is refused (which one was meant is not known).
std::vector<inference::RouteMap::Count> routeCounts(const json& routes, const inference::RouteMap::Grid& grid,
                                                    std::size_t goals, const std::string& source) {
  const std::string where = std::string(kRoutes) + "/counts";
  if (!routes.contains("counts") || !routes["counts"].is_array())
    throw DataFileError(source, 0, where + ": expected an array of [x, y, heading, goal_index, tracks]");
  std::vector<inference::RouteMap::Count> out;
  std::set<std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> seen;
  const json& counts = routes["counts"];
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const std::string at = where + "/" + std::to_string(i);
    const json& c = counts[i];
    if (!c.is_array() || c.size() != 5)
      throw DataFileError(source, 0, at + ": expected [x, y, heading, goal_index, tracks]");
    inference::RouteMap::Count count;
    count.x = index(c[0], grid.nx, at + "/0", "x (a cell of size/0)", source);
    count.y = index(c[1], grid.ny, at + "/1", "y (a cell of size/1)", source);
    count.heading = index(c[2], inference::RouteMap::kHeadings, at + "/2", "heading", source);
    count.goal = index(c[3], goals, at + "/3", "goal_index (into goals)", source);
    if (!c[4].is_number() || !std::isfinite(c[4].get<double>()) || c[4].get<double>() < 0.0)
      throw DataFileError(source, 0, at + "/4: tracks must be a finite number >= 0, got " + c[4].dump());
    count.tracks = c[4].get<double>();
    if (!seen.insert({count.x, count.y, count.heading, count.goal}).second)
      throw DataFileError(source, 0, at + ": repeats an earlier count's cell, heading and goal");
    out.push_back(count);
  }
  return out;
}

}  // namespace

void readRouteMap(const json& doc, const std::string& source, inference::InferenceParams& params) {
  if (!doc.contains("routes")) return;
  const json& routes = doc["routes"];
  if (!routes.is_object()) throw DataFileError(source, 0, std::string(kRoutes) + ": expected an object");
  for (const auto& [key, value] : routes.items())
    if (key != "goals" && key != "cell_m" && key != "prior_tracks" && key != "smoothing_m" &&
        key != "max_goal_distance_m" && key != "min_step_m" && key != "origin" && key != "size" && key != "counts" &&
        key != "learnt_from")
      throw DataFileError(source, 0, std::string(kRoutes) + "/" + key + ": unknown member");
  std::vector<int> ids = goalIdsFromJson(routes, kRoutes, source);
  const inference::RouteMapParams route_params = routeParams(routes, source);
  const inference::RouteMap::Grid grid = routeGrid(routes, source);
  const long double entries = static_cast<long double>(grid.nx) * static_cast<long double>(grid.ny) *
                              inference::RouteMap::kHeadings * static_cast<long double>(ids.size());
  if (entries > static_cast<long double>(kMaxEntries))
    throw DataFileError(source, 0,
                        std::string(kRoutes) + "/size: " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                            " cells x 8 headings x " + std::to_string(ids.size()) + " goals is more than " +
                            std::to_string(kMaxEntries) + " counts (cell_m is in metres)");
  const std::vector<inference::RouteMap::Count> counts = routeCounts(routes, grid, ids.size(), source);
  try {
    params.routes = std::make_shared<const inference::RouteMap>(std::move(ids), grid, route_params, counts);
  } catch (const std::invalid_argument& e) {
    // The constructor checks what is checked above again; a refusal here is still named.
    throw DataFileError(source, 0, std::string(kRoutes) + ": " + e.what());
  }
}

json routeMapJson(const inference::RouteMap& routes) {
  const inference::RouteMapParams& p = routes.params();
  const inference::RouteMap::Grid& grid = routes.grid();
  json counts = json::array();
  for (const auto& c : routes.counts()) {
    // Learnt counts are whole tracks: written as integers, which read back as the same double.
    const bool whole = c.tracks == std::floor(c.tracks) && c.tracks < 9.0e15;
    json tracks = whole ? json(static_cast<std::int64_t>(c.tracks)) : json(c.tracks);
    counts.push_back({c.x, c.y, c.heading, c.goal, tracks});
  }
  return {{"goals", std::vector<int>(routes.goalIds().begin(), routes.goalIds().end())},
          {"cell_m", p.cell_m},
          {"prior_tracks", p.prior_tracks},
          {"smoothing_m", p.smoothing_m},
          {"max_goal_distance_m", p.max_goal_distance_m},
          {"min_step_m", p.min_step_m},
          {"origin", {grid.origin.x, grid.origin.y}},
          {"size", {grid.nx, grid.ny}},
          {"counts", counts}};
}

}  // namespace intent::data
