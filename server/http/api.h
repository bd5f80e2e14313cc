#pragma once
// REST API v1: maps a request (method, target, headers, body) to a Reply. No sockets here, so
// the whole surface is plain function calls; the HTTP session does the I/O.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "http/reply.h"
#include "intent/observability/memory_metrics.h"
#include "intent/observability/metrics.h"
#include "recording/recording_control.h"
#include "robots/robot_control.h"
#include "runner/pipeline_runner.h"

namespace intent::server {

struct ApiRequest {
  std::string_view method;         // "GET", "PUT", ...
  std::string_view target;         // path and query
  std::string_view authorization;  // the Authorization header, "" if absent
  std::string_view content_type;
  std::string_view body;
};

class Api {
 public:
  // token: what "Authorization: Bearer <token>" must carry; empty refuses every state change.
  Api(PipelineRunner& runner, observability::ServerMetrics& metrics, std::string token);

  Reply handle(const ApiRequest& request) const;
  // The transport that commands the site's robots (DDS); without one, robots are listed only.
  // Set before serving starts.
  void setRobots(RobotControl* robots) { robots_ = robots; }
  // Serve the files under dir at / (the dashboard); before the first request only.
  void setWebRoot(std::string dir) { web_root_ = std::move(dir); }
  // GET/POST /v1/recordings; null (a plain replay): they answer 409.
  void setRecordings(RecordingControl* recordings) { recordings_ = recordings; }
  // Its counters go to /metrics with the heap's figures (intent/observability/memory_metrics.h).
  void setHeapTrimmer(const observability::HeapTrimmer* trimmer) { heap_trimmer_ = trimmer; }

 private:
  bool authorised(std::string_view header) const;
  Reply health() const;
  Reply cameras() const;
  Reply agent(const std::string& id) const;
  Reply goals() const;
  Reply putGoals(const ApiRequest& request) const;
  Reply postDetections(const ApiRequest& request) const;
  Reply robotsRequest(const ApiRequest& request, std::string_view path) const;  // robots_api.cpp
  std::vector<RobotStatus> robotStatuses() const;
  std::optional<RobotStatus> findRobot(const std::string& id) const;
  Reply recordings(const ApiRequest& request) const;   // http/recordings_route.cpp
  Reply recordingFile(const std::string& name) const;  // GET /v1/recordings/{name}: the file

  PipelineRunner& runner_;
  observability::ServerMetrics& metrics_;
  std::string token_;
  std::shared_ptr<const std::string> site_json_;
  std::shared_ptr<const std::string> openapi_json_;
  std::chrono::steady_clock::time_point started_;
  RobotControl* robots_ = nullptr;
  std::string web_root_;
  RecordingControl* recordings_ = nullptr;
  const observability::HeapTrimmer* heap_trimmer_ = nullptr;
};

// The OpenAPI 3.0 description of everything Api serves (and WS /v1/stream).
std::string openApiDocument();

}  // namespace intent::server
