#include "recording/session_record.h"

#include "intent/data/goals_json.h"
#include "recording/channel_schemas.h"
#include "site/site_config.h"
#include "snapshot/snapshot_json.h"

namespace intent::recording {

using nlohmann::json;
using server::Snapshot;
using server::TickInputs;

namespace {

json vec(Vec2 v) { return json::array({v.x, v.y}); }
Vec2 vec(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

// The inverse of data::goalsJson()["goals"] (a recording's own, already checked when it was live).
std::vector<inference::Goal> goalsFromJson(const json& goals) {
  std::vector<inference::Goal> out;
  for (const auto& g : goals)
    out.push_back(
        {g.at("id").get<int>(), g.at("name").get<std::string>(), vec(g.at("position")), g.at("radius").get<double>()});
  return out;
}
json cov(const inference::Covariance2& c) { return json::array({c.xx, c.xy, c.yy}); }
inference::Covariance2 cov(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}
// The API writes covariances as a 2 x 2 matrix.
inference::Covariance2 matrix(const json& j) {
  return {j.at(0).at(0).get<double>(), j.at(0).at(1).get<double>(), j.at(1).at(1).get<double>()};
}

json detectionJson(const tracking::Detection& d) {
  json j = {{"camera", d.camera},
            {"ground", vec(d.ground_m)},
            {"score", d.score},
            {"box", json::array({d.box.left, d.box.top, d.box.width, d.box.height})},
            {"covariance", cov(d.ground_covariance_m2)}};
  if (d.file_ground_m) j["file_ground"] = vec(*d.file_ground_m);
  if (!d.appearance.empty()) j["appearance"] = d.appearance;
  return j;
}

tracking::Detection detectionFromJson(const json& j) {
  tracking::Detection d;
  d.camera = j.at("camera").get<int>();
  d.ground_m = vec(j.at("ground"));
  d.score = j.at("score").get<double>();
  const json& b = j.at("box");
  d.box = {b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>(), b.at(3).get<double>()};
  d.ground_covariance_m2 = cov(j.at("covariance"));
  if (j.contains("file_ground")) d.file_ground_m = vec(j["file_ground"]);
  if (j.contains("appearance")) d.appearance = j["appearance"].get<std::vector<double>>();
  return d;
}

json optionalVec(const std::optional<Vec2>& v) { return v ? vec(*v) : json(nullptr); }
std::optional<Vec2> optionalVec(const json& j) {
  if (j.is_null()) return std::nullopt;
  return vec(j);
}

json beliefJson(const server::BeliefInput& b, const std::vector<std::string>& camera_ids) {
  json components = json::array();
  for (const auto& c : b.belief.components) {
    json k = {{"weight", c.gaussian.weight},
              {"mean", vec(c.gaussian.mean)},
              {"covariance", cov(c.gaussian.covariance)},
              {"velocity", vec(c.velocity_mps)}};
    if (!c.appearance.empty()) k["appearance"] = c.appearance;
    components.push_back(std::move(k));
  }
  json j = {{"camera", b.camera}, {"stamp", b.belief.stamp_s}, {"components", std::move(components)}};
  if (b.camera < camera_ids.size()) j["camera_id"] = camera_ids[b.camera];
  return j;
}

server::BeliefInput beliefFromJson(const json& j) {
  server::BeliefInput b;
  b.camera = j.at("camera").get<std::size_t>();
  b.belief.camera = static_cast<int>(b.camera);
  b.belief.stamp_s = j.at("stamp").get<double>();
  for (const auto& k : j.at("components")) {
    tracking::BeliefComponent c;
    c.gaussian = {k.at("weight").get<double>(), vec(k.at("mean")), cov(k.at("covariance"))};
    c.velocity_mps = vec(k.at("velocity"));
    if (k.contains("appearance")) c.appearance = k["appearance"].get<std::vector<double>>();
    b.belief.components.push_back(std::move(c));
  }
  return b;
}

}  // namespace

json inputsJson(const TickInputs& in, const std::vector<std::string>& camera_ids) {
  json cameras = json::array();
  for (std::size_t c = 0; c < in.cameras.size(); ++c) {
    const auto& f = in.cameras[c];
    json dets = json::array();
    for (const auto& d : f.detections) dets.push_back(detectionJson(d));
    cameras.push_back({{"camera", c < camera_ids.size() ? camera_ids[c] : std::to_string(c)},
                       {"has_frame", f.has_frame},
                       {"source_stamp", f.source_stamp_s ? json(*f.source_stamp_s) : json(nullptr)},
                       {"detections", dets}});
  }
  json robots = json::array();
  for (const auto& r : in.robots) {
    json robot = {{"body", r.body}, {"id", r.id}, {"position", vec(r.position)}, {"velocity", vec(r.velocity)}};
    if (r.command) robot["command"] = vec(*r.command);
    robots.push_back(std::move(robot));
  }
  json j = {{"tick", in.tick},       {"stamp", in.stamp_s}, {"on_clock", in.on_clock},
            {"arrived", in.arrived}, {"cameras", cameras},  {"robots", robots}};
  // Only when something arrived: most ticks carry none, and old readers never see the keys.
  if (in.goals) j["goals"] = data::goalsJson(*in.goals)["goals"];
  if (!in.beliefs.empty()) {
    json beliefs = json::array();
    for (const auto& b : in.beliefs) beliefs.push_back(beliefJson(b, camera_ids));
    j["beliefs"] = std::move(beliefs);
  }
  if (!in.robot_poses.empty()) {
    json poses = json::array();
    for (const auto& p : in.robot_poses) {
      json pose{{"robot", p.robot}, {"position", vec(p.position)}, {"velocity", vec(p.velocity)}};
      if (p.source_stamp_s) pose["source_stamp_s"] = *p.source_stamp_s;  // the robot's clock: its velocity
      poses.push_back(std::move(pose));
    }
    j["robot_poses"] = std::move(poses);
  }
  return j;
}

TickInputs inputsFromJson(const json& j) {
  TickInputs in;
  in.tick = j.at("tick").get<std::uint64_t>();
  in.stamp_s = j.at("stamp").get<double>();
  // Recordings from before arrival ticks have every tick on the clock.
  in.on_clock = j.value("on_clock", true);
  in.arrived = j.value("arrived", false);
  for (const auto& c : j.at("cameras")) {
    server::CameraInput f;
    f.has_frame = c.at("has_frame").get<bool>();
    if (!c.at("source_stamp").is_null()) f.source_stamp_s = c["source_stamp"].get<double>();
    for (const auto& d : c.at("detections")) f.detections.push_back(detectionFromJson(d));
    in.cameras.push_back(std::move(f));
  }
  for (const auto& r : j.at("robots"))
    in.robots.push_back({r.at("body").get<std::size_t>(), r.at("id").get<std::string>(), vec(r.at("position")),
                         vec(r.at("velocity")),
                         r.contains("command") ? std::optional<Vec2>(vec(r["command"])) : std::nullopt});
  if (j.contains("goals")) in.goals = goalsFromJson(j["goals"]);
  if (j.contains("beliefs"))
    for (const auto& b : j["beliefs"]) in.beliefs.push_back(beliefFromJson(b));
  if (j.contains("robot_poses"))
    for (const auto& p : j["robot_poses"]) {
      std::optional<double> stamp;
      if (p.contains("source_stamp_s")) stamp = p["source_stamp_s"].get<double>();
      in.robot_poses.push_back({p.at("robot").get<std::string>(), vec(p.at("position")), vec(p.at("velocity")), stamp});
    }
  return in;
}

json commandJson(const server::RobotCommand& c) {
  return {{"robot", c.robot},
          {"source", c.source},
          {"stamp", c.stamp_s},
          {"position", optionalVec(c.position)},
          {"velocity", vec(c.velocity)},
          {"plan", c.plan},
          {"goal", optionalVec(c.goal)}};
}

server::RobotCommand commandFromJson(const json& j) {
  server::RobotCommand c;
  c.robot = j.at("robot").get<std::string>();
  c.source = j.at("source").get<std::string>();
  c.stamp_s = j.at("stamp").get<double>();
  c.position = optionalVec(j.at("position"));
  c.velocity = vec(j.at("velocity"));
  c.plan = j.at("plan").get<std::string>();
  c.goal = optionalVec(j.at("goal"));
  return c;
}

json snapshotRecordJson(const Snapshot& s) {
  json j = server::streamDocument(s);  // tick, stamp, agents, tracks, cameras: exactly what clients got
  j.erase("type");
  j["goals"] = data::goalsJson(s.goals)["goals"];
  json lat = json::array();
  for (const auto& l : s.latencies)
    lat.push_back(
        {{"stage", l.stage}, {"last_ms", l.last_ms}, {"mean_ms", l.mean_ms}, {"max_ms", l.max_ms}, {"runs", l.runs}});
  j["latencies"] = lat;
  const auto& a = s.accuracy;
  j["accuracy"] = {{"available", a.available},           {"truth_people", a.truth_people},
                   {"matched_people", a.matched_people}, {"mean_position_error_m", a.mean_position_error_m},
                   {"goal_accuracy", a.goal_accuracy},   {"goal_accuracy_cumulative", a.goal_accuracy_cumulative},
                   {"goal_samples", a.goal_samples}};
  return j;
}

Snapshot snapshotFromRecord(const json& j) {
  Snapshot s;
  s.tick = j.at("tick").get<std::uint64_t>();
  s.stamp_s = j.at("stamp").get<double>();
  // Recordings from before arrival ticks published on inference ticks only.
  s.inference_stamp_s = j.value("inference_stamp", s.stamp_s);
  s.goals = goalsFromJson(j.at("goals"));
  for (const auto& a : j.at("agents")) {
    server::AgentView v;
    v.id = a.at("id").get<std::string>();
    v.robot = a.at("kind").get<std::string>() == "robot";
    v.position = vec(a.at("position"));
    v.velocity = vec(a.at("velocity"));
    if (a.contains("command")) v.command = vec(a["command"]);
    v.covariance = matrix(a.at("covariance"));
    for (const auto& g : a.at("goals")) v.posterior.push_back(g.at("p").get<double>());
    v.most_likely_goal = a.at("most_likely_goal").get<int>();
    v.expected_time_to_goal_s = a.at("expected_time_to_goal_s").get<double>();
    for (const auto& p : a.at("predicted_path")) v.predicted_path.push_back(vec(p));
    s.agents.push_back(std::move(v));
  }
  for (const auto& t : j.at("tracks"))
    s.tracks.push_back({t.at("id").get<std::uint64_t>(), vec(t.at("position")), vec(t.at("velocity")),
                        matrix(t.at("covariance")), t.at("age_s").get<double>()});
  for (const auto& c : j.at("cameras")) {
    server::CameraView v;
    v.id = c.at("id").get<std::string>();
    v.source = c.at("source").get<std::string>();
    v.live = c.at("status").get<std::string>() == "live";
    v.rate_hz = c.at("rate_hz").get<double>();
    if (!c.at("last_stamp").is_null()) v.last_stamp_s = c["last_stamp"].get<double>();
    v.last_detections = c.at("last_detections").get<std::size_t>();
    s.cameras.push_back(std::move(v));
  }
  for (const auto& l : j.at("latencies"))
    s.latencies.push_back({l.at("stage").get<std::string>(), l.at("last_ms").get<double>(),
                           l.at("mean_ms").get<double>(), l.at("max_ms").get<double>(),
                           l.at("runs").get<std::uint64_t>()});
  const json& a = j.at("accuracy");
  s.accuracy = {a.at("available").get<bool>(),
                a.at("truth_people").get<std::size_t>(),
                a.at("matched_people").get<std::size_t>(),
                a.at("mean_position_error_m").get<double>(),
                a.at("goal_accuracy").get<double>(),
                a.at("goal_accuracy_cumulative").get<double>(),
                a.at("goal_samples").get<std::uint64_t>()};
  return s;
}

std::string siteChannelSchema() {
  return R"J({"$schema":"https://json-schema.org/draft/2020-12/schema","title":"intent site",)J"
         R"J("description":"The site document (schemas/site.schema.json)","type":"object"})J";
}

std::string inputsChannelSchema() { return json::parse(kInputsSchemaText).dump(); }

std::string commandsChannelSchema() { return json::parse(kCommandsSchemaText).dump(); }

std::string snapshotChannelSchema() {
  return R"J({"$schema":"https://json-schema.org/draft/2020-12/schema","title":"intent snapshot",)J"
         R"J("description":"WS /v1/stream's tick message (schemas/stream.schema.json) without type, plus goals, latencies and accuracy",)J"
         R"J("type":"object","required":["tick","stamp","agents","tracks","cameras","goals","latencies","accuracy"]})J";
}

}  // namespace intent::recording
