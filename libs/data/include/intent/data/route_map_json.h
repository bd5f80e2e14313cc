#pragma once
// The route map of an inference parameter file (`intent-eval fit-prior`), beside its "params"
// and "prior_from_goal": a site's walkable layout learnt from its own tracks (route_map.h).
//   "routes": {"goals": [3, 7, 9],              // the site's goal ids; a count's goal is an index here
//              "cell_m": 2.0, "prior_tracks": 2.0,   // RouteMapParams, as used where the map is read
//              "smoothing_m": 2.0, "max_goal_distance_m": 6.0, "min_step_m": 0.05,  // as learnt (optional)
//              "origin": [x, y],                // centre of cell (0, 0), m
//              "size": [nx, ny],                // cells
//              "counts": [[x, y, heading, goal_index, tracks], ...],  // the non-zero ones
//              "learnt_from": {...}}            // what it was counted from (kept, not read)
// heading is 0..7 (0 = +x, counter-clockwise in 45° steps). Which goals is stated, so a site
// whose goals differ is refused at load (GoalInference checks the map's goal ids) instead of
// applying counts to the wrong goals. How much the map counts is "params"'
// route_weight (0: not at all).

#include <string>

#include <nlohmann/json.hpp>

#include "inference/goal_inference.h"
#include "inference/route_map.h"

namespace intent::data {

// Sets params.routes from doc["routes"] (absent: params unchanged). Throws DataFileError naming
// `source` and the JSON path of the bad value.
void readRouteMap(const nlohmann::json& doc, const std::string& source, inference::InferenceParams& params);

// The "routes" object of routes (without "learnt_from"), which readRouteMap reads back as the
// same map.
nlohmann::json routeMapJson(const inference::RouteMap& routes);

}  // namespace intent::data
