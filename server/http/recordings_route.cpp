// GET /v1/recordings: the recordings directory and the active recording.
// POST /v1/recordings (token): {"action": "start", "name": "NAME"} | {"action": "stop"}.
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "http/api.h"
#include "http/static_files.h"
#include "intent/mcap/mcap_writer.h"

namespace intent::server {

Reply Api::recordings(const ApiRequest& req) const {
  using nlohmann::json;
  if (!recordings_) {
    // A plain replay: nothing to list or record (the dashboard still asks).
    if (req.method != "POST") return Reply::json(200, R"({"directory":null,"active":null,"recordings":[]})");
    return errorReply(409, "a replay has no inputs to record (use --reprocess)");
  }
  if (req.method != "POST") return Reply::json(200, recordings_->list().dump());
  if (!authorised(req.authorization)) return unauthorised(token_.empty());
  Reply malformed;
  const auto body = parseBody(req.body, malformed);
  if (!body) return malformed;
  const json& doc = *body;
  if (!doc.is_object()) return errorReply(400, "malformed JSON");
  const std::string action = doc.value("action", json()).is_string() ? doc["action"].get<std::string>() : "";
  try {
    if (action == "start") {
      if (!doc.contains("name") || !doc["name"].is_string()) {
        const std::string p = "/name";
        return errorReply(400, "is required (a string)", &p);
      }
      const std::string path = recordings_->startNamed(doc["name"].get<std::string>());
      return Reply::json(200, json{{"recording", path}, {"state", "recording"}}.dump());
    }
    if (action == "stop") {
      if (!recordings_->stop()) return errorReply(409, "nothing is being recorded");
      return Reply::json(200, json{{"state", "stopped"}}.dump());
    }
  } catch (const std::invalid_argument& e) {
    const std::string p = "/name";
    return errorReply(400, e.what(), &p);
  } catch (const std::logic_error& e) {
    return errorReply(409, e.what());
  } catch (const recording::McapIoError& e) {
    return errorReply(503, e.what());
  }
  const std::string p = "/action";
  return errorReply(400, "must be \"start\" or \"stop\"", &p);
}

Reply Api::recordingFile(const std::string& name) const {
  // The file itself, for a viewer in the page (Rerun's web viewer) or a download. Only names
  // of the recordings directory; the active recording is served as far as it has been written.
  if (!recordings_ || !RecordingControl::validName(name) || !name.ends_with(".mcap"))
    return errorReply(404, "no such recording");
  auto file = serveStatic(recordings_->directory(), "/" + name);
  if (!file) return errorReply(404, "no such recording");
  return std::move(*file);
}

}  // namespace intent::server
