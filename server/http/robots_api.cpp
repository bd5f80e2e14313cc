// REST for the site's robots: GET /v1/robots, GET /v1/robots/{id}, POST /v1/robots/{id}/goal,
// POST /v1/robots/{id}/stop. Commands need the token; a goal off the floor is a 400, an
// unknown robot a 404, a simulated robot (which walks the demo's own goals) a 409.

#include <nlohmann/json.hpp>

#include "http/api.h"
#include "intent/json/json_check.h"
#include "planning/floor_guard.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

using nlohmann::json;

json point(const std::optional<Vec2>& p) { return p ? json::array({p->x, p->y}) : json(nullptr); }

json robotJson(const RobotStatus& r) {
  return {{"id", r.id},
          {"source", r.source},
          {"connected", r.connected},
          {"position", point(r.position)},
          {"velocity", {r.velocity.x, r.velocity.y}},
          {"plan", r.plan},
          {"goal", point(r.goal)},
          {"command", {r.command.x, r.command.y}},
          {"pose_age_s", r.pose_age_s ? json(*r.pose_age_s) : json(nullptr)},
          {"floor", {{"place", r.floor_place}, {"reason", r.floor_reason}}}};
}

bool onFloor(const inference::Region& f, Vec2 p) {
  return p.x >= f.min.x && p.x <= f.max.x && p.y >= f.min.y && p.y <= f.max.y;
}

}  // namespace

std::vector<RobotStatus> Api::robotStatuses() const {
  // The demo world's robots (and, in a replay, every recorded one) as the snapshot has them;
  // then those the transport commands, as it knows them.
  std::vector<RobotStatus> out;
  const auto s = runner_.latest();
  for (const auto& c : runner_.site().robots) {
    if (robots_ && c.source == "dds") continue;
    RobotStatus r;
    r.id = c.id;
    r.source = c.source;
    r.plan = "cycle";
    if (s)
      for (const auto& a : s->agents)
        if (a.id == c.id) {
          r.position = a.position;
          r.velocity = a.velocity;
          if (a.command) r.command = *a.command;
          r.connected = true;
          const auto& site = runner_.site();
          const auto check = planning::checkFloor(a.position, c.radius_m, site.floor, site.walls);
          r.floor_place = planning::floorPlaceName(check.place);
          r.floor_reason = check.reason;
        }
    out.push_back(r);
  }
  if (robots_)
    for (auto& r : robots_->robots()) out.push_back(std::move(r));
  return out;
}

std::optional<RobotStatus> Api::findRobot(const std::string& id) const {
  for (auto& r : robotStatuses())
    if (r.id == id) return r;
  return std::nullopt;
}

Reply Api::robotsRequest(const ApiRequest& req, std::string_view path) const {
  const bool get = req.method == "GET" || req.method == "HEAD";
  if (path == "/v1/robots") {
    if (!get) return methodNotAllowed("GET, HEAD");
    json list = json::array();
    for (const auto& r : robotStatuses()) list.push_back(robotJson(r));
    return Reply::json(200, json{{"robots", list}}.dump());
  }
  std::string_view rest = path.substr(std::string_view("/v1/robots/").size());
  const auto slash = rest.find('/');
  const std::string id(rest.substr(0, slash));
  const std::string_view action = slash == std::string_view::npos ? "" : rest.substr(slash + 1);
  if (action.empty()) {
    if (!get) return methodNotAllowed("GET, HEAD");
    if (const auto r = findRobot(id)) return Reply::json(200, robotJson(*r).dump());
    return errorReply(404, "no robot '" + id + "'");
  }
  if (action != "goal" && action != "stop") return errorReply(404, "no such resource");
  if (req.method != "POST") return methodNotAllowed("POST");
  if (!authorised(req.authorization)) return unauthorised(token_.empty());
  const auto robot = findRobot(id);
  if (!robot) return errorReply(404, "no robot '" + id + "'");
  if (robot->source != "dds") return errorReply(409, "robot '" + id + "' is simulated: it walks the demo's own goals");
  if (!robots_) return errorReply(409, "robot '" + id + "' is not commanded here: this is a replay");
  if (const auto refusal = robots_->commandRefusal(); !refusal.empty()) return errorReply(409, refusal);

  if (action == "stop") {
    robots_->stop(id);
    return Reply::json(202, json{{"robot", id}, {"plan", "stop"}}.dump());
  }
  Reply malformed;
  const auto body = parseBody(req.body, malformed);
  if (!body) return malformed;
  const json& doc = *body;
  try {
    requireObject(doc, "");
    onlyMembers(doc, {"position", "goal", "plan"}, "");
    if (doc.size() != 1) throw JsonError("", "give exactly one of position, goal or plan");
    const SiteConfig& site = runner_.site();
    const auto s = runner_.latest();
    const auto& goals = s ? s->goals : site.goals;
    planning::GoalPlan plan = planning::GoalPlan::stop();
    if (doc.contains("position")) {
      const Point2 p = intent::server::point(doc["position"], "/position");
      if (!onFloor(site.floor, {p.x, p.y})) throw JsonError("/position", "is outside the site's floor");
      plan = planning::GoalPlan::single({p.x, p.y});
    } else if (doc.contains("goal")) {
      const json& g = doc["goal"];
      const std::string key = g.is_string() ? g.get<std::string>() : g.is_number_integer() ? g.dump() : "";
      if (key.empty() || key.size() > 64) throw JsonError("/goal", "must be a goal's id or name");
      const inference::Goal* found = nullptr;
      for (const auto& goal : goals)
        if (std::to_string(goal.id) == key || goal.name == key) found = &goal;
      if (!found) throw JsonError("/goal", "no goal '" + key + "' in the site");
      plan = planning::GoalPlan::single(found->position);
    } else {
      const std::string kind = string(doc["plan"], "/plan", 16);
      if (kind == "cycle") {
        if (goals.empty()) throw JsonError("/plan", "the site has no goals to cycle through");
        std::vector<Vec2> points;
        for (const auto& g : goals) points.push_back(g.position);
        plan = planning::GoalPlan::cycle(planning::clockwiseTour(points, robot->position.value_or(Vec2{})));
      } else if (kind != "stop") {
        throw JsonError("/plan", "must be \"cycle\" or \"stop\"");
      }
    }
    if (plan.kind() == planning::GoalPlan::Kind::kStop) {
      robots_->stop(id);
    } else {
      robots_->setPlan(id, plan);
    }
    const auto goal = plan.current();
    return Reply::json(202, json{{"robot", id}, {"plan", plan.kindName()}, {"goal", point(goal)}}.dump());
  } catch (const JsonError& e) {
    return fromJsonError(e);
  }
}

}  // namespace intent::server
