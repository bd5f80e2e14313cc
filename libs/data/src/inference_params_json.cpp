#include "intent/data/inference_params_json.h"

#include <cmath>

#include "eval/goal_fit.h"
#include "intent/data/data_file_error.h"
#include "intent/data/goal_prior_json.h"
#include "intent/data/json_file.h"

namespace intent::data {

using nlohmann::json;

inference::InferenceParams inferenceParamsFromJson(const json& doc, const std::string& source,
                                                   inference::InferenceParams base) {
  if (!doc.is_object() || !doc.contains("params") || !doc["params"].is_object())
    throw DataFileError(source, 0, "/params: expected an object of parameter values");
  const auto known = eval::fittedParameters();
  for (const auto& [key, value] : doc["params"].items()) {
    const std::string where = "/params/" + key;
    const eval::FitParameter* parameter = nullptr;
    for (const auto& p : known)
      if (p.name == key) parameter = &p;
    if (parameter == nullptr) throw DataFileError(source, 0, where + ": unknown parameter");
    double v;
    if (value.is_boolean()) v = value.get<bool>() ? 1.0 : 0.0;
    else if (value.is_number()) v = value.get<double>();
    else throw DataFileError(source, 0, where + ": must be a number, got " + value.dump());
    if (!std::isfinite(v) || v < 0.0) throw DataFileError(source, 0, where + ": must be finite and >= 0");
    parameter->set(base, v);
  }
  readGoalPrior(doc, source, base);
  // The constructor's checks, reported against the file; over the prior's goals when it has one
  // (where they are is not known here: the site checks its goals are these).
  std::vector<inference::Goal> goals;
  for (const int id : base.prior_from_goal_ids) goals.push_back({id, "", {0.0, 0.0}, 1.0});
  if (goals.empty()) goals.push_back({0, "", {0.0, 0.0}, 1.0});
  try {
    inference::GoalInference check(goals, base);
  } catch (const std::invalid_argument& e) {
    throw DataFileError(source, 0, std::string("/params: ") + e.what());
  }
  return base;
}

InferenceParamsFile readInferenceParams(const std::string& path) {
  InferenceParamsFile file{path, {}, readJsonFile(path)};
  file.params = inferenceParamsFromJson(file.document, path);
  return file;
}

json inferenceParamsJson(const inference::InferenceParams& params) {
  json out = json::object();
  for (const auto& p : eval::fittedParameters()) {
    if (p.name == "preferred_speed_from_observed") out[p.name] = p.get(params) != 0.0;
    else out[p.name] = p.get(params);
  }
  return out;
}

}  // namespace intent::data
