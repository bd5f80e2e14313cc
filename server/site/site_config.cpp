#include "site/site_config.h"

#include "intent/dds/belief_partition.h"
#include "intent/dds/ros_names.h"

#include <set>

#include "intent/data/goals_json.h"
#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

using nlohmann::json;

inference::Region region(const json& j, const std::string& path) {
  onlyMembers(j, {"min", "max"}, path);
  const Point2 lo = point(member(j, "min", path), childPath(path, "min"));
  const Point2 hi = point(member(j, "max", path), childPath(path, "max"));
  if (!(hi.x > lo.x && hi.y > lo.y)) throw JsonError(path, "max must exceed min on both axes");
  return {{lo.x, lo.y}, {hi.x, hi.y}};
}

bool inside(const inference::Region& r, Vec2 p) {
  return p.x >= r.min.x && p.x <= r.max.x && p.y >= r.min.y && p.y <= r.max.y;
}

CameraConfig camera(const json& j, const std::string& path, std::size_t index, const inference::Region& floor) {
  onlyMembers(j, {"id", "source", "rate_hz", "simulated", "replay", "frames", "calibration", "field_of_view"}, path);
  CameraConfig c;
  c.id = string(member(j, "id", path), childPath(path, "id"), 64);
  c.source = string(member(j, "source", path), childPath(path, "source"));
  if (c.source != "simulated" && c.source != "external" && c.source != "replay" && c.source != "frames" &&
      c.source != "dds")
    throw JsonError(childPath(path, "source"),
                    "must be \"simulated\", \"external\", \"replay\", \"frames\" or \"dds\"");
  if (c.source == "dds" && !dds::isBeliefCameraId(c.id))
    throw JsonError(childPath(path, "id"), std::string("a DDS camera's id names its partition (intent/camera/<id>): ") +
                                               dds::kBeliefCameraIdRule);
  if (c.source == "replay") {
    const std::string rp = childPath(path, "replay");
    const json& r = member(j, "replay", path);
    onlyMembers(r, {"calibration", "detections", "format", "min_score", "fps"}, rp);
    c.replay.calibration = string(member(r, "calibration", rp), childPath(rp, "calibration"), 1024);
    c.replay.detections = string(member(r, "detections", rp), childPath(rp, "detections"), 1024);
    if (r.contains("format")) c.replay.format = string(r["format"], childPath(rp, "format"));
    if (c.replay.format != "keypoint_rcnn" && c.replay.format != "motchallenge")
      throw JsonError(childPath(rp, "format"), "must be \"keypoint_rcnn\" or \"motchallenge\"");
    c.replay.min_score = numberOr(r, "min_score", rp, 0.5, -1e9, 1e9);
    c.replay.fps = numberOr(r, "fps", rp, 7.0, 0.1, 1000.0);
  } else if (j.contains("replay")) {
    throw JsonError(childPath(path, "replay"), "only a replay camera has replay parameters");
  }
  if (c.source == "frames") {
    const std::string fp = childPath(path, "frames");
    const json& f = member(j, "frames", path);
    onlyMembers(f, {"folder", "fps", "record_every"}, fp);
    c.frames.folder = string(member(f, "folder", fp), childPath(fp, "folder"), 1024);
    c.frames.fps = numberOr(f, "fps", fp, 7.0, 0.1, 1000.0);
    if (f.contains("record_every"))
      c.frames.record_every = static_cast<int>(integer(f["record_every"], childPath(fp, "record_every"), 1, 100000));
    if (!j.contains("calibration"))
      throw JsonError(childPath(path, "calibration"), "a frames camera needs its calibration (Tsai XML)");
  } else if (j.contains("frames")) {
    throw JsonError(childPath(path, "frames"), "only a frames camera has frames parameters");
  }
  if (j.contains("calibration")) {
    if (c.source != "external" && c.source != "dds" && c.source != "frames")
      throw JsonError(childPath(path, "calibration"),
                      "only an external, frames or dds camera has a calibration here (a replay camera's is in replay)");
    c.calibration = string(j["calibration"], childPath(path, "calibration"), 1024);
  }
  if (j.contains("field_of_view")) {
    if (c.source != "external" && c.source != "dds")
      throw JsonError(childPath(path, "field_of_view"),
                      "only an external or dds camera has a field_of_view here (a simulated camera's is in simulated)");
    c.field_of_view = region(j["field_of_view"], childPath(path, "field_of_view"));
  }
  c.expected_rate_hz = numberOr(j, "rate_hz", path, 30.0, 0.1, 1000.0);
  if (c.source == "simulated") {
    const std::string sp = childPath(path, "simulated");
    const json& s = member(j, "simulated", path);
    onlyMembers(s,
                {"foot", "height_m", "field_of_view", "noise_std_m", "miss_probability", "false_positives_per_frame",
                 "occlusion_width_m"},
                sp);
    auto& p = c.simulated;
    p.camera = static_cast<int>(index);
    const Point2 foot = point(member(s, "foot", sp), childPath(sp, "foot"));
    p.foot_m = {foot.x, foot.y};
    p.height_m = numberOr(s, "height_m", sp, 3.0, 1.8, 50.0);
    p.field_of_view = region(member(s, "field_of_view", sp), childPath(sp, "field_of_view"));
    p.noise_std_m = numberOr(s, "noise_std_m", sp, 0.08, 0.0, 2.0);
    p.miss_probability = numberOr(s, "miss_probability", sp, 0.05, 0.0, 1.0);
    p.false_positives_per_frame = numberOr(s, "false_positives_per_frame", sp, 0.05, 0.0, 20.0);
    p.occlusion_width_m = numberOr(s, "occlusion_width_m", sp, 0.3, 0.0, 2.0);
    if (!inside(floor, p.foot_m)) throw JsonError(childPath(sp, "foot"), "must be on the floor");
  } else if (j.contains("simulated")) {
    throw JsonError(childPath(path, "simulated"), "only a simulated camera has simulation parameters");
  }
  return c;
}

}  // namespace

std::vector<inference::Goal> parseGoals(const json& goals, const std::string& path, const inference::Region& floor) {
  std::vector<inference::Goal> out = data::parseGoals(goals, path);
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!inside(floor, out[i].position))
      throw JsonError(childPath(childPath(path, i), "position"), "must be on the floor");
  return out;
}

std::size_t simulatedRobots(const SiteConfig& site) {
  std::size_t n = 0;
  for (const auto& r : site.robots) n += r.source == "simulated" ? 1 : 0;
  return n;
}

SiteConfig parseSite(const json& doc) {
  onlyMembers(doc, {"$schema", "name", "floor", "walls", "goals", "cameras", "robots", "simulation", "rates", "params", "http", "dds",
                    "inference_params"},
              "");
  SiteConfig site;
  site.document = doc;
  site.inference = parseSiteInferenceParams(doc);
  site.name = string(member(doc, "name", ""), "/name", 64);
  site.floor = region(member(doc, "floor", ""), "/floor");

  if (doc.contains("walls")) {
    const json& walls = requireArray(doc["walls"], "/walls", 0, 1000);
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const std::string wp = childPath("/walls", i);
      onlyMembers(walls[i], {"a", "b"}, wp);
      const Point2 a = point(member(walls[i], "a", wp), childPath(wp, "a"));
      const Point2 b = point(member(walls[i], "b", wp), childPath(wp, "b"));
      site.walls.push_back({{a.x, a.y}, {b.x, b.y}});
    }
  }
  const auto& f = site.floor;
  site.walls.push_back({{f.min.x, f.min.y}, {f.max.x, f.min.y}});
  site.walls.push_back({{f.max.x, f.min.y}, {f.max.x, f.max.y}});
  site.walls.push_back({{f.max.x, f.max.y}, {f.min.x, f.max.y}});
  site.walls.push_back({{f.min.x, f.max.y}, {f.min.x, f.min.y}});

  site.goals = parseGoals(member(doc, "goals", ""), "/goals", site.floor);

  const json& cameras = requireArray(member(doc, "cameras", ""), "/cameras", 1, 64);
  std::set<std::string> camera_ids;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    site.cameras.push_back(camera(cameras[i], childPath("/cameras", i), i, site.floor));
    if (!camera_ids.insert(site.cameras.back().id).second)
      throw JsonError(childPath(childPath("/cameras", i), "id"), "duplicate camera id");
    if (site.cameras.back().source == "simulated") site.simulation.enabled = true;
  }

  if (doc.contains("robots")) {
    const json& robots = requireArray(doc["robots"], "/robots", 0, 32);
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
      site.robots.push_back(r);
    }
  }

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

  if (doc.contains("rates")) {
    const json& r = doc["rates"];
    onlyMembers(r, {"tracking_hz", "inference_hz", "min_tick_interval_ms"}, "/rates");
    site.rates.tracking_hz = numberOr(r, "tracking_hz", "/rates", 30.0, 1.0, 120.0);
    site.rates.inference_hz = numberOr(r, "inference_hz", "/rates", 10.0, 0.5, 60.0);
    if (site.rates.inference_hz > site.rates.tracking_hz)
      throw JsonError("/rates/inference_hz", "must not exceed tracking_hz");
    site.rates.min_tick_interval_ms = numberOr(r, "min_tick_interval_ms", "/rates", 5.0, 1.0, 1000.0);
    if (site.rates.min_tick_interval_ms > 1000.0 / site.rates.tracking_hz)
      throw JsonError("/rates/min_tick_interval_ms", "must not exceed the tracking period, 1000 / tracking_hz ms");
  }
  if (doc.contains("http")) site.http = parseHttpLimits(doc["http"], "/http");
  if (doc.contains("dds")) site.dds_enclave = parseDdsEnclave(doc["dds"], "/dds");
  if (doc.contains("params")) {
    const json& p = doc["params"];
    onlyMembers(p,
                {"goal_switch_rate_per_s", "prediction_horizon_s", "prediction_step_s", "camera_stale_after_s",
                 "history_length", "fusion_gate_sigma"},
                "/params");
    auto& a = site.params;
    a.goal_switch_rate_per_s = numberOr(p, "goal_switch_rate_per_s", "/params", 0.1, 0.0, 100.0);
    a.prediction_horizon_s = numberOr(p, "prediction_horizon_s", "/params", 4.0, 0.0, 30.0);
    a.prediction_step_s = numberOr(p, "prediction_step_s", "/params", 0.2, 0.02, 5.0);
    a.camera_stale_after_s = numberOr(p, "camera_stale_after_s", "/params", 1.0, 0.05, 60.0);
    a.fusion_gate_sigma = numberOr(p, "fusion_gate_sigma", "/params", 3.0, 1.0, 10.0);
    if (p.contains("history_length"))
      a.history_length = static_cast<std::size_t>(integer(p["history_length"], "/params/history_length", 1, 1000));
  }
  return site;
}

}  // namespace intent::server
