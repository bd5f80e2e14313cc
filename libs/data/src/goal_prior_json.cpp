#include "intent/data/goal_prior_json.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "intent/data/data_file_error.h"

namespace intent::data {

using nlohmann::json;

namespace {

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

}  // namespace

std::vector<int> goalIdsFromJson(const json& object, const std::string& pointer, const std::string& source) {
  if (!object.contains("goals") || !object["goals"].is_array() || object["goals"].empty())
    throw DataFileError(source, 0, pointer + "/goals: expected a non-empty array of goal ids");
  std::vector<int> ids;
  std::set<int> seen;
  for (std::size_t i = 0; i < object["goals"].size(); ++i) {
    const json& id = object["goals"][i];
    const std::string where = pointer + "/goals/" + std::to_string(i);
    if (!id.is_number_integer()) throw DataFileError(source, 0, where + ": must be an integer goal id");
    if (!seen.insert(id.get<int>()).second) throw DataFileError(source, 0, where + ": duplicate goal id");
    ids.push_back(id.get<int>());
  }
  return ids;
}

namespace {

std::vector<double> priorRow(const json& row, std::size_t h, std::size_t goals, const std::string& source) {
  const std::string where = "/prior_from_goal/rows/" + std::to_string(h);
  if (!row.is_array() || row.size() != goals)
    throw DataFileError(source, 0, where + ": expected " + std::to_string(goals) + " numbers, one per goal");
  std::vector<double> out;
  double sum = 0.0;
  for (std::size_t g = 0; g < goals; ++g) {
    if (!row[g].is_number()) throw DataFileError(source, 0, where + "/" + std::to_string(g) + ": must be a number");
    const double p = row[g].get<double>();
    if (!std::isfinite(p) || p < 0.0)
      throw DataFileError(source, 0, where + "/" + std::to_string(g) + ": must be finite and >= 0");
    out.push_back(p);
    sum += p;
  }
  if (std::abs(sum - 1.0) > kRowSumTolerance)
    throw DataFileError(source, 0, where + ": sums to " + shortNumber(sum) + ", must sum to 1");
  return out;
}

}  // namespace

void readGoalPrior(const json& doc, const std::string& source, inference::InferenceParams& params) {
  if (!doc.contains("prior_from_goal")) return;
  const json& prior = doc["prior_from_goal"];
  if (!prior.is_object()) throw DataFileError(source, 0, "/prior_from_goal: expected an object");
  for (const auto& [key, value] : prior.items())
    if (key != "goals" && key != "rows" && key != "distance_m" && key != "learnt_from")
      throw DataFileError(source, 0, "/prior_from_goal/" + key + ": unknown member");
  const std::vector<int> ids = goalIdsFromJson(prior, "/prior_from_goal", source);
  if (!prior.contains("rows") || !prior["rows"].is_array() || prior["rows"].size() != ids.size())
    throw DataFileError(source, 0,
                        "/prior_from_goal/rows: expected " + std::to_string(ids.size()) + " rows, one per goal");
  std::vector<std::vector<double>> rows;
  for (std::size_t h = 0; h < ids.size(); ++h) rows.push_back(priorRow(prior["rows"][h], h, ids.size(), source));
  if (prior.contains("distance_m")) {
    const json& d = prior["distance_m"];
    if (!d.is_number() || !std::isfinite(d.get<double>()) || d.get<double>() < 0.0)
      throw DataFileError(source, 0, "/prior_from_goal/distance_m: must be a number >= 0 (m)");
    params.prior_from_goal_distance_m = d.get<double>();
  }
  params.prior_from_goal = std::move(rows);
  params.prior_from_goal_ids = ids;
}

json goalPriorJson(const std::vector<inference::Goal>& goals, const inference::InferenceParams& params) {
  if (params.prior_from_goal.size() != goals.size() || goals.empty())
    throw std::invalid_argument("goalPriorJson: one prior row per goal needed");
  json ids = json::array(), rows = json::array();
  for (const auto& g : goals) ids.push_back(g.id);
  for (const auto& weights : params.prior_from_goal) {
    if (weights.size() != goals.size()) throw std::invalid_argument("goalPriorJson: one weight per goal needed");
    double sum = 0.0;
    for (const double w : weights) sum += w;
    if (!(sum > 0.0)) throw std::invalid_argument("goalPriorJson: a row with no weight");
    json row = json::array();
    for (const double w : weights) row.push_back(w / sum);
    rows.push_back(row);
  }
  return {{"goals", ids}, {"rows", rows}, {"distance_m", params.prior_from_goal_distance_m}};
}

}  // namespace intent::data
