#pragma once
// The goal transition prior of an inference parameter file (`intent-eval fit-prior`), beside
// its "params":
//   "prior_from_goal": {"goals": [3, 7, 9],                  // the site's goal ids, in row order
//                       "rows": [[0.1, 0.6, 0.3], ...],       // row h: where people at goal h go
//                       "distance_m": 6.0,                    // InferenceParams::prior_from_goal_distance_m
//                       "learnt_from": {...}}                 // what it was counted from (kept, not read)
// Each row is a probability distribution over the same goals: non-negative, summing to 1
// within kRowSumTolerance. Which goals is stated, so a site whose goals differ is refused at
// load (GoalInference checks InferenceParams::prior_from_goal_ids) instead of applying rows to
// the wrong goals.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "inference/goal_inference.h"

namespace intent::data {

inline constexpr double kRowSumTolerance = 1e-6;

// The distinct integer ids of object["goals"] (non-empty), in order; `pointer` is object's JSON
// path, for errors. Throws DataFileError.
std::vector<int> goalIdsFromJson(const nlohmann::json& object, const std::string& pointer, const std::string& source);

// Sets params' prior_from_goal, prior_from_goal_ids and prior_from_goal_distance_m from
// doc["prior_from_goal"] (absent: params unchanged). Throws DataFileError naming `source` and
// the JSON path of the bad value.
void readGoalPrior(const nlohmann::json& doc, const std::string& source, inference::InferenceParams& params);

// {"goals", "rows", "distance_m"}: params' prior over these goals, each row normalised to sum
// to 1. Throws std::invalid_argument when params has no prior or it is not one row per goal.
nlohmann::json goalPriorJson(const std::vector<inference::Goal>& goals, const inference::InferenceParams& params);

}  // namespace intent::data
