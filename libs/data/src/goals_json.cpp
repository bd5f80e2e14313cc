#include <cmath>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "intent/data/data_file_error.h"
#include "intent/data/json_file.h"
#include "intent/data/trajectories.h"

namespace intent::data {

namespace {

using nlohmann::json;

double finiteNumber(const json& j, const std::string& path, const std::string& where) {
  if (!j.is_number()) throw DataFileError(path, 0, where + ": must be a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw DataFileError(path, 0, where + ": must be finite");
  return v;
}

}  // namespace

std::vector<inference::Goal> readGoalsJson(const std::string& path) {
  const json doc = readJsonFile(path);
  if (!doc.is_object() || !doc.contains("goals") || !doc["goals"].is_array())
    throw DataFileError(path, 0, "/goals: expected an array of goals");
  std::vector<inference::Goal> goals;
  std::set<int> ids;
  const json& list = doc["goals"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = "/goals/" + std::to_string(i);
    const json& g = list[i];
    if (!g.is_object()) throw DataFileError(path, 0, where + ": expected an object");
    for (const char* key : {"id", "x", "y"})
      if (!g.contains(key)) throw DataFileError(path, 0, where + ": missing \"" + key + "\"");
    if (!g["id"].is_number_integer()) throw DataFileError(path, 0, where + "/id: must be an integer");
    const int id = g["id"].get<int>();
    if (!ids.insert(id).second) throw DataFileError(path, 0, where + "/id: duplicate id " + std::to_string(id));
    inference::Goal goal;
    goal.id = id;
    goal.name = g.contains("name") && g["name"].is_string() ? g["name"].get<std::string>() : "goal " + std::to_string(id);
    goal.position = {finiteNumber(g["x"], path, where + "/x"), finiteNumber(g["y"], path, where + "/y")};
    goal.radius_m = g.contains("radius") ? finiteNumber(g["radius"], path, where + "/radius") : 1.0;
    if (!(goal.radius_m > 0.0)) throw DataFileError(path, 0, where + "/radius: must be > 0");
    goals.push_back(std::move(goal));
  }
  if (goals.empty()) throw DataFileError(path, 0, "/goals: no goals");
  return goals;
}

std::vector<inference::Goal> readGoals(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".json") return readGoalsJson(path);
  return readGoalsCsv(path);
}

}  // namespace intent::data
