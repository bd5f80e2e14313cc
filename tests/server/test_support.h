#pragma once
// Shared by the integration tests: JSON over the real client, polling with a deadline.

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "intent/client/http_client.h"
#include "server_process.h"

namespace intent::test {

inline client::Endpoint endpointOf(const ServerProcess& s) { return {"127.0.0.1", std::to_string(s.port())}; }

inline client::HttpResponse get(const ServerProcess& s, const std::string& target) {
  client::HttpRequest r;
  r.target = target;
  return client::fetch(endpointOf(s), r);
}

inline client::HttpResponse send(const ServerProcess& s, const std::string& method, const std::string& target,
                                 const std::string& body, const std::string& token = "") {
  client::HttpRequest r;
  r.method = method;
  r.target = target;
  r.body = body;
  if (!token.empty()) r.headers["Authorization"] = "Bearer " + token;
  return client::fetch(endpointOf(s), r);
}

inline bool waitUntil(const std::function<bool()>& ready, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return ready();
}

inline constexpr const char* kToken = "test-token-123";

}  // namespace intent::test
