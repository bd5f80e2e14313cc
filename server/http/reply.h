#pragma once
// What a route answers: status, content type and a body that may be shared with a snapshot
// (GET /v1/agents hands out the snapshot's own serialised string, no copy).

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "intent/json/json_check.h"

namespace intent::server {

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::shared_ptr<const std::string> body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra: Allow, WWW-Authenticate

  static Reply json(int status, std::string body) {
    return {status, "application/json", std::make_shared<const std::string>(std::move(body)), {}};
  }
};

// {"error": message, "path": JSON Pointer or null}
Reply errorReply(int status, const std::string& message, const std::string* path = nullptr);
// 401 with WWW-Authenticate; the message says whether the server has a token at all.
Reply unauthorised(bool server_has_no_token);
// 405 with the Allow header listing what the resource takes.
Reply methodNotAllowed(const char* allow);
// A request body as JSON, or nullopt with `error` set to the 400 "malformed JSON".
std::optional<nlohmann::json> parseBody(std::string_view body, Reply& error);
// 400 naming the JSON path and the reason of a schema refusal.
Reply fromJsonError(const json_check::JsonError& e);

}  // namespace intent::server
