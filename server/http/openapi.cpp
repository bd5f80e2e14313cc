#include <nlohmann/json.hpp>

#include "http/api.h"

namespace intent::server {

namespace {

using nlohmann::json;

json schemaRef(const char* file) { return {{"$ref", std::string("https://intent.invalid/schemas/") + file}}; }

json jsonResponse(const char* description, const char* schema_file) {
  return {{"description", description}, {"content", {{"application/json", {{"schema", schemaRef(schema_file)}}}}}};
}

json errorResponse(const char* description) { return jsonResponse(description, "error.schema.json"); }
json queryParameter(const char* name, const char* description) {
  return {{"name", name},
          {"in", "query"},
          {"required", false},
          {"description", description},
          {"schema", {{"type", "string"}}}};
}

// What a client reads: the site, its cameras, agents and tracks, and the service itself.
json readPaths(const json& id_parameter) {
  return {{"/v1/health",
           {{"get",
             {{"summary", "Liveness, pipeline progress and the demo's live accuracy"},
              {"responses", {{"200", jsonResponse("ok", "health.schema.json")}}}}}}},
          {"/v1/site",
           {{"get",
             {{"summary", "The site configuration as loaded"},
              {"responses", {{"200", jsonResponse("the site file", "site.schema.json")}}}}}}},
          {"/v1/cameras",
           {{"get",
             {{"summary", "Each camera with status live|stale, measured rate and last stamp"},
              {"responses", {{"200", jsonResponse("cameras", "cameras.schema.json")}}}}}}},
          {"/v1/agents",
           {{"get",
             {{"summary", "Every agent of the latest snapshot with its goal posterior"},
              {"responses", {{"200", jsonResponse("agents", "agents.schema.json")}}}}}}},
          {"/v1/agents/{id}",
           {{"get",
             {{"summary", "One agent with its recent posterior history"},
              {"parameters", id_parameter},
              {"responses",
               {{"200", jsonResponse("the agent", "agent.schema.json")}, {"404", errorResponse("unknown agent")}}}}}}},
          {"/v1/tracks",
           {{"get",
             {{"summary", "Fused person tracks (global ids)"},
              {"responses", {{"200", jsonResponse("tracks", "tracks.schema.json")}}}}}}},
          {"/metrics",
           {{"get",
             {{"summary", "Prometheus text: stage latencies, agents, cameras, clients, requests"},
              {"responses", {{"200", {{"description", "text/plain; version=0.0.4"}}}}}}}}},
          {"/openapi.json",
           {{"get", {{"summary", "This document"}, {"responses", {{"200", {{"description", "OpenAPI 3.0"}}}}}}}}}};
}

// What changes state, with the bearer token: recordings, the goal set, posted detections.
json changePaths(const json& bearer) {
  return {
      {"/v1/recordings",
       {{"get",
         {{"summary", "The recordings directory's MCAP files and the active recording (docs/visual-log.md)"},
          {"responses",
           {{"200", jsonResponse("the directory's recordings and the active one (null/empty in a plain replay)",
                                 "recordings.schema.json")}}}}},
        {"post",
         {{"summary", "Start ({action: start, name}) or stop ({action: stop}) a recording"},
          {"security", bearer},
          {"requestBody",
           {{"required", true},
            {"content", {{"application/json", {{"schema", schemaRef("recording_control.schema.json")}}}}}}},
          {"responses",
           {{"200",
             jsonResponse("{recording: path, state: recording} or {state: stopped}", "recording_state.schema.json")},
            {"400", errorResponse("malformed JSON, unknown action or a bad name")},
            {"401", errorResponse("missing or wrong bearer token")},
            {"409", errorResponse("already recording, or nothing to stop")},
            {"503", errorResponse("the file cannot be created")}}}}}}},
      {"/v1/goals",
       {{"get", {{"summary", "The goal set"}, {"responses", {{"200", jsonResponse("goals", "goals.schema.json")}}}}},
        {"put",
         {{"summary", "Replace the goal set (inference starts over)"},
          {"security", bearer},
          {"requestBody",
           {{"required", true}, {"content", {{"application/json", {{"schema", schemaRef("goals.schema.json")}}}}}}},
          {"responses",
           {{"200", jsonResponse("the accepted goals", "goals.schema.json")},
            {"400", errorResponse("malformed JSON or a schema violation (path names it)")},
            {"401", errorResponse("missing or wrong token")},
            {"409", errorResponse("a hot standby that does not drive: it takes the driver's goal set")},
            {"413", errorResponse("body over 64 KiB")}}}}}}},
      {"/v1/detections",
       {{"post",
         {{"summary", "Detections of an external detector: camera id, stamp, ground points (m)"},
          {"security", bearer},
          {"requestBody",
           {{"required", true},
            {"content", {{"application/json", {{"schema", schemaRef("detections.schema.json")}}}}}}},
          {"responses",
           {{"202", jsonResponse("queued for the next tracking tick", "detections_accepted.schema.json")},
            {"400", errorResponse("malformed JSON, a schema violation or an unknown camera")},
            {"401", errorResponse("missing or wrong token")},
            {"413", errorResponse("body over 64 KiB")},
            {"503", errorResponse("the pipeline's queue is full")}}}}}}}};
}

// The robots, and where a DDS robot goes.
json robotPaths(const json& bearer, const json& id_parameter) {
  return {
      {"/v1/robots",
       {{"get",
         {{"summary", "The site's robots: simulated ones and external DDS robots (pose, plan, last command)"},
          {"responses", {{"200", jsonResponse("robots", "robots.schema.json")}}}}}}},
      {"/v1/robots/{id}",
       {{"get",
         {{"summary", "One robot"},
          {"parameters", id_parameter},
          {"responses",
           {{"200", jsonResponse("the robot", "robot.schema.json")}, {"404", errorResponse("unknown robot")}}}}}}},
      {"/v1/robots/{id}/goal",
       {{"post",
         {{"summary",
           "Where a DDS robot goes: {\"position\": [x, y]} | {\"goal\": id or name} | {\"plan\": \"cycle\"|\"stop\"}. "
           "The HRVO planner commands it at 10 Hz on rt/<id>/cmd_vel around everyone's predicted paths."},
          {"security", bearer},
          {"parameters", id_parameter},
          {"requestBody",
           {{"required", true},
            {"content", {{"application/json", {{"schema", schemaRef("robot_goal.schema.json")}}}}}}},
          {"responses",
           {{"202", jsonResponse("the new plan", "robot_goal_accepted.schema.json")},
            {"400", errorResponse("malformed JSON, a goal off the floor or an unknown site goal")},
            {"401", errorResponse("missing or wrong token")},
            {"404", errorResponse("unknown robot")},
            {"409", errorResponse("a simulated robot: it walks the demo's own goals")}}}}}}},
      {"/v1/robots/{id}/stop",
       {{"post",
         {{"summary", "A zero command at once; the robot holds still until given a goal"},
          {"security", bearer},
          {"parameters", id_parameter},
          {"responses",
           {{"202", jsonResponse("stopped", "robot_goal_accepted.schema.json")},
            {"401", errorResponse("missing or wrong token")},
            {"404", errorResponse("unknown robot")},
            {"409", errorResponse("a simulated robot")}}}}}}}};
}

// The two WebSocket feeds.
json streamPaths() {
  return {{"/v1/stream",
           {{"get",
             {{"summary",
               "WebSocket: one message per inference tick and per tick for data that arrived (posted "
               "detections, a DDS belief) (stream.schema.json). The client may send "
               "a subscription (subscription.schema.json): {\"agents\": [ids], \"fields\": [names], "
               "\"rate_hz\": r, \"region\": {\"min\", \"max\"}}, or give it in the query. A slow "
               "client gets only the newest snapshot."},
              {"parameters",
               json::array({queryParameter("encoding",
                                           "json (default), cbor (the same documents, binary) or "
                                           "compact (CBOR deltas at fixed resolutions, docs/api.md)"),
                            queryParameter("agents", "agent ids, comma-separated"),
                            queryParameter("fields", "agent fields, comma-separated (subscription.schema.json)"),
                            queryParameter("rate_hz", "at most this many messages a second"),
                            queryParameter("region", "x0,y0,x1,y1 (m): agents inside only")})},
              {"responses",
               {{"101", {{"description", "switching to WebSocket"}}},
                {"400", errorResponse("a bad query parameter (path names it: ?encoding, /fields/1)")},
                {"426", errorResponse("not a WebSocket upgrade")}}}}}}},
          {"/v1/foxglove",
           {{"get",
             {{"summary",
               "WebSocket, subprotocol foxglove.websocket.v1 (the Foxglove WebSocket protocol): the "
               "recording's channels advertised, each tick's messages as binary frames to subscribers."},
              {"responses",
               {{"101", {{"description", "switching to WebSocket"}}},
                {"400", errorResponse("the upgrade does not offer foxglove.websocket.v1")},
                {"426", errorResponse("not a WebSocket upgrade")}}}}}}}};
}

}  // namespace

// The paths come in groups by what they are for; the document's keys are sorted, so the
// grouping does not show in it.
std::string openApiDocument() {
  const json bearer = json::array({{{"bearer", json::array()}}});
  const json id_parameter =
      json::array({{{"name", "id"}, {"in", "path"}, {"required", true}, {"schema", {{"type", "string"}}}}});
  json paths = readPaths(id_parameter);
  paths.update(changePaths(bearer));
  paths.update(robotPaths(bearer, id_parameter));
  paths.update(streamPaths());
  json doc = {{"openapi", "3.0.3"},
              {"info",
               {{"title", "intent API"},
                {"version", "1"},
                {"description",
                 "People tracked across cameras, where each is heading, live. Errors are "
                 "{\"error\": message, \"path\": JSON Pointer or null}. 405 for a wrong method."}}},
              {"paths", paths},
              {"components", {{"securitySchemes", {{"bearer", {{"type", "http"}, {"scheme", "bearer"}}}}}}}};
  return doc.dump(1);
}

}  // namespace intent::server
