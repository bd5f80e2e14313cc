#include "http/api.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "http/prometheus_text.h"
#include "http/static_files.h"
#include "intent/data/goals_json.h"
#include "intent/json/json_check.h"
#include "site/site_inference_params.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

using nlohmann::json;

constexpr std::size_t kMaxPointsPerPost = 512;

// Compares in time independent of where the strings first differ, so response timing does not
// reveal how much of a guessed token was right.
bool sameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

}  // namespace

std::optional<json> parseBody(std::string_view body, Reply& error) {
  json doc = json::parse(body.begin(), body.end(), nullptr, false);
  if (doc.is_discarded()) {
    error = errorReply(400, "malformed JSON");
    return std::nullopt;
  }
  return doc;
}

Reply fromJsonError(const JsonError& e) { return errorReply(400, e.reason(), &e.path()); }

Reply unauthorised(bool server_has_no_token) {
  Reply r =
      errorReply(401, server_has_no_token ? "state changes are disabled: the server has no token (set INTENT_TOKEN)"
                                          : "missing or wrong bearer token");
  r.headers.emplace_back("WWW-Authenticate", "Bearer");
  return r;
}

Reply methodNotAllowed(const char* allow) {
  Reply r = errorReply(405, "method not allowed");
  r.headers.emplace_back("Allow", allow);
  return r;
}

Reply errorReply(int status, const std::string& message, const std::string* path) {
  json body = {{"error", message}, {"path", path ? json(*path) : json(nullptr)}};
  // Messages may quote what the client sent (an agent id from the URL): invalid UTF-8 there is
  // replaced, not a reason to fail the answer.
  return Reply::json(status, body.dump(-1, ' ', false, json::error_handler_t::replace));
}

Api::Api(PipelineRunner& runner, observability::ServerMetrics& metrics, std::string token)
    : runner_(runner),
      metrics_(metrics),
      token_(std::move(token)),
      site_json_(std::make_shared<const std::string>(runner.site().document.dump())),
      openapi_json_(std::make_shared<const std::string>(openApiDocument())),
      started_(std::chrono::steady_clock::now()) {}

bool Api::authorised(std::string_view header) const {
  constexpr std::string_view kBearer = "Bearer ";
  if (token_.empty() || header.substr(0, kBearer.size()) != kBearer) return false;
  return sameSecret(header.substr(kBearer.size()), token_);
}

Reply Api::handle(const ApiRequest& req) const {
  std::string_view path = req.target.substr(0, req.target.find('?'));
  const bool get = req.method == "GET" || req.method == "HEAD";
  const auto only_get = [&](auto&& make) { return get ? make() : methodNotAllowed("GET, HEAD"); };

  if (path == "/v1/health") return only_get([&] { return health(); });
  if (path == "/v1/site") return only_get([&] { return Reply{200, "application/json", site_json_, {}}; });
  if (path == "/v1/cameras") return only_get([&] { return cameras(); });
  if (path == "/v1/agents")
    return only_get([&] {
      const auto s = runner_.latest();
      return s ? Reply{200, "application/json", s->agents_json, {}}
               : Reply::json(200, R"({"stamp":0,"tick":0,"agents":[]})");
    });
  if (path.starts_with("/v1/agents/")) {
    const std::string id(path.substr(std::string_view("/v1/agents/").size()));
    return only_get([&] { return agent(id); });
  }
  if (path == "/v1/tracks")
    return only_get([&] {
      const auto s = runner_.latest();
      return s ? Reply{200, "application/json", s->tracks_json, {}} : Reply::json(200, R"({"stamp":0,"tracks":[]})");
    });
  if (path == "/v1/goals") {
    if (get) return goals();
    if (req.method == "PUT") return putGoals(req);
    return methodNotAllowed("GET, HEAD, PUT");
  }
  if (path == "/v1/detections") {
    if (req.method == "POST") return postDetections(req);
    return methodNotAllowed("POST");
  }
  if (path == "/v1/robots" || path.starts_with("/v1/robots/")) return robotsRequest(req, path);
  if (path == "/v1/recordings") {
    if (get || req.method == "POST") return recordings(req);
    return methodNotAllowed("GET, HEAD, POST");
  }
  if (path.starts_with("/v1/recordings/")) {
    const std::string name(path.substr(std::string_view("/v1/recordings/").size()));
    return only_get([&] { return recordingFile(name); });
  }
  if (path == "/metrics")
    return only_get([&] {
      const auto s = runner_.latest();
      std::string text = prometheusText(metrics_, s.get());
      std::ostringstream extra;
      if (robots_) robots_->writeMetrics(extra);
      if (recordings_) recordings_->writeMetrics(extra);
      observability::writeHeapMetrics(extra, heap_trimmer_);
      text += extra.str();
      return Reply{200, "text/plain; version=0.0.4", std::make_shared<const std::string>(std::move(text)), {}};
    });
  if (path == "/openapi.json") return only_get([&] { return Reply{200, "application/json", openapi_json_, {}}; });
  if (path == "/v1/stream") return errorReply(426, "WS /v1/stream needs a WebSocket upgrade");
  if (path == "/v1/foxglove")
    return errorReply(426, "WS /v1/foxglove needs a WebSocket upgrade (subprotocol foxglove.websocket.v1)");
  if (get && !path.starts_with("/v1/"))
    if (auto file = serveStatic(web_root_, path)) return std::move(*file);
  return errorReply(404, "no such resource");
}

Reply Api::health() const {
  const auto s = runner_.latest();
  json body = {{"status", "ok"},
               {"site", runner_.site().name},
               {"uptime_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count()},
               {"tick", s ? s->tick : 0},
               {"stamp", s ? s->stamp_s : 0.0},
               {"agents", s ? s->agents.size() : 0},
               {"tracks", s ? s->tracks.size() : 0},
               {"stream_clients", metrics_.stream_clients.load()}};
  std::size_t live = 0;
  if (s)
    for (const auto& c : s->cameras) live += c.live ? 1 : 0;
  body["cameras_live"] = live;
  body["cameras"] = runner_.site().cameras.size();
  if (const auto f = robots_ ? robots_->failover() : std::nullopt) {
    body["failover"] = {{"role", f->role},
                        {"driving", f->driving},
                        {"driver", f->driver},
                        {"self", f->self},
                        {"takeovers", f->takeovers}};
  }
  if (s && s->accuracy.available) {
    const auto& a = s->accuracy;
    body["accuracy"] = {{"people", a.truth_people},
                        {"tracked_people", a.matched_people},
                        {"position_error_m", a.mean_position_error_m},
                        {"goal_accuracy", a.goal_accuracy},
                        {"goal_accuracy_cumulative", a.goal_accuracy_cumulative},
                        {"goal_samples", a.goal_samples}};
  }
  return Reply::json(200, body.dump());
}

Reply Api::cameras() const {
  const auto s = runner_.latest();
  if (s) return Reply::json(200, camerasJson(*s).dump());
  Snapshot empty;
  for (const auto& c : runner_.site().cameras)
    empty.cameras.push_back({c.id, cameraKindName(c.source), false, 0.0, std::nullopt, 0});
  return Reply::json(200, camerasJson(empty).dump());
}

Reply Api::agent(const std::string& id) const {
  const auto s = runner_.latest();
  json detail = s ? agentDetailJson(*s, id) : json(nullptr);
  if (detail.is_null()) return errorReply(404, "no agent '" + id + "' in the latest snapshot");
  return Reply::json(200, detail.dump());
}

Reply Api::goals() const {
  const auto s = runner_.latest();
  return Reply::json(200, data::goalsJson(s ? s->goals : runner_.site().goals).dump());
}

Reply Api::putGoals(const ApiRequest& req) const {
  if (!authorised(req.authorization)) return unauthorised(token_.empty());
  // A standby that does not drive takes the driver's goal set (dds/site_goals_share.h): its own
  // would be overwritten at the driver's next change, and lost to the driver.
  if (robots_)
    if (const auto refusal = robots_->commandRefusal(); !refusal.empty()) return errorReply(409, refusal);
  Reply error;
  const auto doc = parseBody(req.body, error);
  if (!doc) return error;
  try {
    onlyMembers(*doc, {"goals"}, "");
    auto goals = parseGoals(member(*doc, "goals", ""), "/goals", runner_.site().floor);
    // A transition prior or route map learnt for the site's goals does not apply to others (its
    // rows and counts would describe the wrong places): refused here rather than dropped or
    // misapplied later.
    if (const GoalsMismatch m = goalsMismatch(runner_.site().inference, goals); !m.why.empty())
      return errorReply(409, m.why);
    json accepted = data::goalsJson(goals);
    runner_.setGoals(std::move(goals));
    return Reply::json(200, accepted.dump());
  } catch (const JsonError& e) {
    return fromJsonError(e);
  }
}

Reply Api::postDetections(const ApiRequest& req) const {
  if (!authorised(req.authorization)) return unauthorised(token_.empty());
  Reply error;
  const auto doc = parseBody(req.body, error);
  if (!doc) return error;
  try {
    onlyMembers(*doc, {"camera", "stamp", "points", "boxes"}, "");
    const std::string camera = string(member(*doc, "camera", ""), "/camera", 64);
    const auto& cams = runner_.site().cameras;
    std::size_t index = cams.size();
    for (std::size_t i = 0; i < cams.size(); ++i)
      if (cams[i].id == camera) index = i;
    if (index == cams.size()) throw JsonError("/camera", "unknown camera '" + camera + "'");
    PostedDetections d;
    d.camera = index;
    d.stamp_s = finiteNumber(member(*doc, "stamp", ""), "/stamp", 0.0, 1e12);
    if (!doc->contains("points") && !doc->contains("boxes")) throw JsonError("/points", "is required (or boxes)");
    if (doc->contains("points")) {
      const json& points = requireArray((*doc)["points"], "/points", 0, kMaxPointsPerPost);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Point2 p = point(points[i], childPath("/points", i));
        // Bounded so that nothing downstream can overflow: no site is 10 km across.
        if (std::abs(p.x) > 1e4 || std::abs(p.y) > 1e4)
          throw JsonError(childPath("/points", i), "coordinates must be within 10 km of the origin");
        d.points_m.push_back({p.x, p.y});
      }
    }
    if (doc->contains("boxes")) {
      // Image boxes [left, top, width, height] (pixels): the bottom centre is the foot point,
      // taken to the ground through the camera's calibration.
      const auto& model = cams[index].model;
      if (!model) throw JsonError("/boxes", "camera '" + camera + "' has no calibration: send ground points");
      const json& boxes = requireArray((*doc)["boxes"], "/boxes", 0, kMaxPointsPerPost);
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        const std::string bp = childPath("/boxes", i);
        if (!boxes[i].is_array() || boxes[i].size() != 4) throw JsonError(bp, "must be [left, top, width, height]");
        double v[4];
        for (std::size_t k = 0; k < 4; ++k) v[k] = finiteNumber(boxes[i][k], childPath(bp, k), -1e5, 1e5);
        if (!(v[2] > 0.0 && v[3] > 0.0)) throw JsonError(bp, "width and height must be positive");
        const auto foot = model->imageToGround({v[0] + 0.5 * v[2], v[1] + v[3]});
        if (!foot || std::abs(foot->x) > 1e4 || std::abs(foot->y) > 1e4)
          throw JsonError(bp, "the box's foot point does not meet the ground within 10 km");
        d.points_m.push_back(*foot);
      }
    }
    if (d.points_m.size() > kMaxPointsPerPost)
      throw JsonError("", "at most " + std::to_string(kMaxPointsPerPost) + " detections per post");
    const std::size_t n = d.points_m.size();
    if (!runner_.post(std::move(d))) {
      metrics_.detections_rejected.fetch_add(1);
      return errorReply(503, "the pipeline's detection queue is full; retry later");
    }
    metrics_.detections_posted.fetch_add(1);
    return Reply::json(202, json{{"accepted", n}, {"camera", camera}}.dump());
  } catch (const JsonError& e) {
    return fromJsonError(e);
  }
}

}  // namespace intent::server
