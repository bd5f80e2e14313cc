#include "intent/data/goals_json.h"

#include <set>
#include <string>

#include "intent/data/data_file_error.h"
#include "intent/data/json_file.h"
#include "intent/data/trajectories.h"
#include "intent/json/json_check.h"

namespace intent::data {

using nlohmann::json;
using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

std::vector<inference::Goal> parseGoals(const json& goals, const std::string& path) {
  requireArray(goals, path, 1, 1000);
  std::vector<inference::Goal> out;
  std::set<long long> ids;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const std::string gp = childPath(path, i);
    const json& g = goals[i];
    onlyMembers(g, {"id", "name", "position", "radius"}, gp);
    inference::Goal goal;
    const long long id = integer(member(g, "id", gp), childPath(gp, "id"), 0, 1'000'000'000);
    if (!ids.insert(id).second) throw JsonError(childPath(gp, "id"), "duplicate goal id " + std::to_string(id));
    goal.id = static_cast<int>(id);
    goal.name = g.contains("name") ? string(g["name"], childPath(gp, "name"), 64) : "goal " + std::to_string(id);
    const Point2 p = point(member(g, "position", gp), childPath(gp, "position"));
    goal.position = {p.x, p.y};
    goal.radius_m = numberOr(g, "radius", gp, 0.5, 0.05, 10.0);
    out.push_back(goal);
  }
  return out;
}

json goalsJson(const std::vector<inference::Goal>& goals) {
  json list = json::array();
  for (const auto& g : goals)
    list.push_back(
        {{"id", g.id}, {"name", g.name}, {"position", {g.position.x, g.position.y}}, {"radius", g.radius_m}});
  return {{"goals", list}};
}

std::vector<inference::Goal> readGoalsJson(const std::string& path) {
  const json doc = readJsonFile(path);
  try {
    return parseGoals(member(doc, "goals", ""), "/goals");
  } catch (const JsonError& e) {
    throw DataFileError(path, 0, e.what());  // the same refusal, with the file it is about
  }
}

std::vector<inference::Goal> readGoals(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext == ".json") return readGoalsJson(path);
  return readGoalsCsv(path);
}

}  // namespace intent::data
