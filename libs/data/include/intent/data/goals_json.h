#pragma once
// The one JSON form of a goal set, {"goals": [{"id", "name", "position", "radius"}]} (metres):
// what GET and PUT /v1/goals speak, what a site file holds under "goals" and what a goals file
// given to intent-eval holds, so an answer of GET /v1/goals saved to a file is a goals file.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inference/goal_set.h"

namespace intent::data {

// The "goals" array (path: its JSON Pointer). id an integer in [0, 1e9], unique; name optional
// (default "goal <id>", at most 64 characters); position [x, y], finite; radius optional
// (default 0.5, in [0.05, 10]); 1 to 1000 goals; no other members. Throws json_check::JsonError.
std::vector<inference::Goal> parseGoals(const nlohmann::json& goals, const std::string& path);

// The inverse: {"goals": [...]}.
nlohmann::json goalsJson(const std::vector<inference::Goal>& goals);

}  // namespace intent::data
