#pragma once
// A fitted inference parameter file (`intent-eval fit --out params.json`), read by intent-eval
// and by intentd (site "inference_params"):
//   {"params": {"velocity_sigma_mps": 0.3, "evidence_time_s": 0.8, ...},
//    "fit": {"trained_on": ["eth", ...], "nll": 0.61, "evaluations": 17}}
// "params" holds the names of eval::fittedParameters(), route_weight, learn_from_tracks and
// learn_margin_m (units in the names; the flags true or false); a missing name keeps the
// default, an unknown one is an error. "fit" says where the values came from. An optional
// "prior_from_goal" (intent-eval fit-prior) is a goal transition prior over named goals
// (goal_prior_json.h), an optional "routes" the site's route map over the same goals
// (route_map_json.h).

#include <string>

#include <nlohmann/json.hpp>

#include "inference/goal_inference.h"

namespace intent::data {

struct InferenceParamsFile {
  std::string path;
  inference::InferenceParams params;
  nlohmann::json document;  // the whole file, for recordings to keep
};

// Throws DataFileError naming the file and the JSON path of a bad value.
InferenceParamsFile readInferenceParams(const std::string& path);
// Applies a {"params": {...}} document to base; `source` names it in errors.
inference::InferenceParams inferenceParamsFromJson(const nlohmann::json& doc, const std::string& source,
                                                   inference::InferenceParams base = {});
// {"velocity_sigma_mps": ..., "route_weight": ...}: the file's parameters' values in params.
nlohmann::json inferenceParamsJson(const inference::InferenceParams& params);

}  // namespace intent::data
