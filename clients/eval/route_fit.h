#pragma once
// The route map part of intent-eval fit-prior: a site's walkable layout (inference::RouteMap)
// learnt from the same tracks as its transition prior, as the parameter file's "routes"
// (route_map_json.h).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/trajectory.h"
#include "inference/goal_set.h"

namespace intent::eval_cli {

// How much the route map counts (InferenceParams::route_weight) when --params gives
// no non-zero value: the exponent the leave-one-scene-out folds chose (docs/inference.md).
inline constexpr double kDefaultRouteWeight = 1.0;

// Every track's positions in time order, in id order.
std::vector<std::vector<Vec2>> tracksInTimeOrder(const std::vector<eval::TrajectorySample>& samples);

// "routes": the map of RouteMap(goals, tracks) with default RouteMapParams, and where it was
// learnt from (the trajectories and goals files named).
nlohmann::json learntRoutes(const std::vector<inference::Goal>& goals,
                            const std::vector<eval::TrajectorySample>& samples, const std::string& trajectories_file,
                            const std::string& goals_file);

}  // namespace intent::eval_cli
