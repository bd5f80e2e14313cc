#include "site/site_config.h"

#include "intent/dds/ros_names.h"

#include <set>

#include "intent/data/goals_json.h"
#include "intent/json/json_check.h"
#include "site/site_region.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

using nlohmann::json;

std::vector<inference::Goal> parseGoals(const json& goals, const std::string& path, const inference::Region& floor) {
  std::vector<inference::Goal> out = data::parseGoals(goals, path);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!insideRegion(floor, out[i].position))
      throw JsonError(childPath(childPath(path, i), "position"), "must be on the floor");
  return out;
}

std::size_t simulatedRobots(const SiteConfig& site) {
  std::size_t n = 0;
  for (const auto& r : site.robots) n += r.source == "simulated" ? 1 : 0;
  return n;
}

namespace {

std::vector<motion::WallSegment> parseWalls(const json& j) {
  std::vector<motion::WallSegment> out;
  const json& walls = requireArray(j, "/walls", 0, 1000);
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const std::string wp = childPath("/walls", i);
    onlyMembers(walls[i], {"a", "b"}, wp);
    const Point2 a = point(member(walls[i], "a", wp), childPath(wp, "a"));
    const Point2 b = point(member(walls[i], "b", wp), childPath(wp, "b"));
    out.push_back({{a.x, a.y}, {b.x, b.y}});
  }
  return out;
}

RatesConfig parseRates(const json& r) {
  RatesConfig rates;
  onlyMembers(r, {"tracking_hz", "inference_hz", "min_tick_interval_ms"}, "/rates");
  rates.tracking_hz = numberOr(r, "tracking_hz", "/rates", 30.0, 1.0, 120.0);
  rates.inference_hz = numberOr(r, "inference_hz", "/rates", 10.0, 0.5, 60.0);
  if (rates.inference_hz > rates.tracking_hz) throw JsonError("/rates/inference_hz", "must not exceed tracking_hz");
  rates.min_tick_interval_ms = numberOr(r, "min_tick_interval_ms", "/rates", 5.0, 1.0, 1000.0);
  if (rates.min_tick_interval_ms > 1000.0 / rates.tracking_hz)
    throw JsonError("/rates/min_tick_interval_ms", "must not exceed the tracking period, 1000 / tracking_hz ms");
  return rates;
}

std::vector<RobotConfig> parseRobots(const json& j) {
  std::vector<RobotConfig> out;
  const json& robots = requireArray(j, "/robots", 0, 32);
  std::set<std::string> robot_ids;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string rp = childPath("/robots", i);
    onlyMembers(robots[i], {"id", "radius_m", "speed_mps", "source"}, rp);
    RobotConfig r;
    r.id = string(member(robots[i], "id", rp), childPath(rp, "id"), 64);
    if (!robot_ids.insert(r.id).second) throw JsonError(childPath(rp, "id"), "duplicate robot id");
    r.radius_m = numberOr(robots[i], "radius_m", rp, 0.3, 0.05, 2.0);
    r.speed_mps = numberOr(robots[i], "speed_mps", rp, 0.6, 0.05, 3.0);
    if (robots[i].contains("source")) r.source = string(robots[i]["source"], childPath(rp, "source"));
    if (r.source != "simulated" && r.source != "dds")
      throw JsonError(childPath(rp, "source"), "must be \"simulated\" or \"dds\"");
    if (r.source == "dds" && !dds::isRosName(r.id))
      throw JsonError(childPath(rp, "id"),
                      std::string("a DDS robot's id names its topics (rt/<id>/cmd_vel): ") + dds::kRosNameRule);
    out.push_back(r);
  }
  return out;
}

AlgorithmConfig parseParams(const json& p) {
  onlyMembers(p,
              {"goal_switch_rate_per_s", "prediction_horizon_s", "prediction_step_s", "camera_stale_after_s",
               "history_length", "fusion_gate_sigma"},
              "/params");
  AlgorithmConfig a;
  a.goal_switch_rate_per_s = numberOr(p, "goal_switch_rate_per_s", "/params", 0.1, 0.0, 100.0);
  a.prediction_horizon_s = numberOr(p, "prediction_horizon_s", "/params", 4.0, 0.0, 30.0);
  a.prediction_step_s = numberOr(p, "prediction_step_s", "/params", 0.2, 0.02, 5.0);
  a.camera_stale_after_s = numberOr(p, "camera_stale_after_s", "/params", 1.0, 0.05, 60.0);
  a.fusion_gate_sigma = numberOr(p, "fusion_gate_sigma", "/params", 3.0, 1.0, 10.0);
  if (p.contains("history_length"))
    a.history_length = static_cast<std::size_t>(integer(p["history_length"], "/params/history_length", 1, 1000));
  return a;
}

}  // namespace

SiteConfig parseSite(const json& doc) {
  onlyMembers(doc,
              {"$schema", "name", "floor", "walls", "goals", "cameras", "robots", "simulation", "rates", "params",
               "http", "dds", "inference_params"},
              "");
  SiteConfig site;
  site.document = doc;
  site.inference = parseSiteInferenceParams(doc);
  site.name = string(member(doc, "name", ""), "/name", 64);
  site.floor = parseRegion(member(doc, "floor", ""), "/floor");

  if (doc.contains("walls")) site.walls = parseWalls(doc["walls"]);
  const auto& f = site.floor;
  site.walls.push_back({{f.min.x, f.min.y}, {f.max.x, f.min.y}});
  site.walls.push_back({{f.max.x, f.min.y}, {f.max.x, f.max.y}});
  site.walls.push_back({{f.max.x, f.max.y}, {f.min.x, f.max.y}});
  site.walls.push_back({{f.min.x, f.max.y}, {f.min.x, f.min.y}});

  site.goals = parseGoals(member(doc, "goals", ""), "/goals", site.floor);
  if (const GoalsMismatch m = goalsMismatch(site.inference, site.goals); !m.why.empty()) {
    const json& given = doc["inference_params"];  // inline, or --inference-params FILE inlined
    const std::string file =
        given.contains("file") && given["file"].is_string() ? " (" + given["file"].get<std::string>() + ")" : "";
    throw JsonError("/inference_params/" + m.member + "/goals", m.why + file);
  }

  // Before the cameras: a camera's rate is bounded by the clock's.
  if (doc.contains("rates")) site.rates = parseRates(doc["rates"]);
  const json& cameras = requireArray(member(doc, "cameras", ""), "/cameras", 1, 64);
  std::set<std::string> camera_ids;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    site.cameras.push_back(parseCamera(cameras[i], childPath("/cameras", i), i, site.floor, site.rates.tracking_hz));
    if (!camera_ids.insert(site.cameras.back().id).second)
      throw JsonError(childPath(childPath("/cameras", i), "id"), "duplicate camera id");
    if (site.cameras.back().is<SimulatedCameraConfig>()) site.simulation.enabled = true;
  }

  if (doc.contains("robots")) site.robots = parseRobots(doc["robots"]);

  if (doc.contains("simulation")) {
    const json& s = doc["simulation"];
    onlyMembers(s, {"people", "seed"}, "/simulation");
    if (s.contains("people"))
      site.simulation.people = static_cast<std::size_t>(integer(s["people"], "/simulation/people", 0, 1000));
    if (s.contains("seed"))
      site.simulation.seed = static_cast<std::uint64_t>(integer(s["seed"], "/simulation/seed", 0, 1LL << 62));
  }
  if (!site.simulation.enabled && simulatedRobots(site) > 0)
    throw JsonError("/robots", "robots are simulated: a site with robots needs a simulated camera");
  if (site.simulation.enabled && site.goals.size() < 2)
    throw JsonError("/goals", "a simulated site needs at least two goals to walk between");

  if (doc.contains("http")) site.http = parseHttpLimits(doc["http"], "/http");
  if (doc.contains("dds")) site.dds_enclave = parseDdsEnclave(doc["dds"], "/dds");
  if (doc.contains("params")) site.params = parseParams(doc["params"]);
  return site;
}

}  // namespace intent::server
