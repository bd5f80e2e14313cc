#include "intent/data/inference_params_json.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "eval/goal_fit.h"
#include "intent/data/data_file_error.h"
#include "intent/data/goal_prior_json.h"
#include "intent/data/json_file.h"
#include "intent/data/route_map_json.h"

namespace intent::data {

using nlohmann::json;

namespace {

// The file's "params": the fitted ones, how much a route map counts (fitted apart from the
// others: eval::fitRouteEvidence), and whether the site learns as it runs.
std::vector<eval::FitParameter> fileParameters() {
  std::vector<eval::FitParameter> out = eval::fittedParameters();
  out.push_back({"route_weight",
                 {},
                 [](inference::InferenceParams& p, double v) { p.route_weight = v; },
                 [](const inference::InferenceParams& p) { return p.route_weight; }});
  out.push_back({"learn_from_tracks",
                 {},
                 [](inference::InferenceParams& p, double v) { p.learn_from_tracks = v != 0.0; },
                 [](const inference::InferenceParams& p) { return p.learn_from_tracks ? 1.0 : 0.0; }});
  out.push_back({"learn_margin_m",
                 {},
                 [](inference::InferenceParams& p, double v) { p.learn_margin_m = v; },
                 [](const inference::InferenceParams& p) { return p.learn_margin_m; }});
  return out;
}

bool isFlag(const std::string& name) { return name == "preferred_speed_from_observed" || name == "learn_from_tracks"; }

std::string idList(std::span<const int> ids) {
  std::string out = "[";
  for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + std::to_string(ids[i]);
  return out + "]";
}

// The goals the constructor's checks run over: the prior's or the route map's (which must be
// the same), where they are not known here (the site checks its goals are these).
std::vector<inference::Goal> namedGoals(const inference::InferenceParams& params, const std::string& source) {
  std::span<const int> ids(params.prior_from_goal_ids);
  if (params.routes) {
    const std::span<const int> route_ids = params.routes->goalIds();
    if (!ids.empty() && !std::equal(ids.begin(), ids.end(), route_ids.begin(), route_ids.end()))
      throw DataFileError(source, 0,
                          "/routes/goals: " + idList(route_ids) + " but prior_from_goal is over goals " + idList(ids) +
                              ": both must be the site's goals, in order");
    ids = route_ids;
  }
  std::vector<inference::Goal> goals;
  for (const int id : ids) goals.push_back({id, "", {0.0, 0.0}, 1.0});
  if (goals.empty()) goals.push_back({0, "", {0.0, 0.0}, 1.0});
  return goals;
}

}  // namespace

inference::InferenceParams inferenceParamsFromJson(const json& doc, const std::string& source,
                                                   inference::InferenceParams base) {
  if (!doc.is_object() || !doc.contains("params") || !doc["params"].is_object())
    throw DataFileError(source, 0, "/params: expected an object of parameter values");
  const auto known = fileParameters();
  for (const auto& [key, value] : doc["params"].items()) {
    const std::string where = "/params/" + key;
    const eval::FitParameter* parameter = nullptr;
    for (const auto& p : known)
      if (p.name == key) parameter = &p;
    if (parameter == nullptr) throw DataFileError(source, 0, where + ": unknown parameter");
    double v;
    if (isFlag(key) && !value.is_boolean())
      throw DataFileError(source, 0, where + ": must be true or false, got " + value.dump());
    if (value.is_boolean()) v = value.get<bool>() ? 1.0 : 0.0;
    else if (value.is_number()) v = value.get<double>();
    else throw DataFileError(source, 0, where + ": must be a number, got " + value.dump());
    if (!std::isfinite(v) || v < 0.0) throw DataFileError(source, 0, where + ": must be finite and >= 0");
    parameter->set(base, v);
  }
  readGoalPrior(doc, source, base);
  readRouteMap(doc, source, base);
  // The constructor's checks, reported against the file.
  const std::vector<inference::Goal> goals = namedGoals(base, source);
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
  for (const auto& p : fileParameters()) {
    if (isFlag(p.name)) out[p.name] = p.get(params) != 0.0;
    else out[p.name] = p.get(params);
  }
  return out;
}

}  // namespace intent::data
