// The site file's network sections: "http", the connection limits of intentd's HTTP/WebSocket
// listener, and "dds", the DDS Security enclave intentd joins the domain with.

#include "site/site_config.h"

#include "intent/json/json_check.h"

namespace intent::server {

using namespace json_check;  // checks of untrusted JSON, naming the JSON Pointer

namespace {

std::chrono::milliseconds seconds(const nlohmann::json& j, const char* key, const std::string& path,
                                  std::chrono::milliseconds fallback, double max_s) {
  const double s = numberOr(j, key, path, std::chrono::duration<double>(fallback).count(), 0.1, max_s);
  return std::chrono::milliseconds(static_cast<std::int64_t>(s * 1000.0 + 0.5));
}

}  // namespace

HttpLimits parseHttpLimits(const nlohmann::json& j, const std::string& path) {
  onlyMembers(j, {"max_connections", "request_timeout_s", "idle_timeout_s", "body_bytes", "header_bytes"}, path);
  HttpLimits limits;
  if (j.contains("max_connections"))
    limits.max_connections = integer(j["max_connections"], childPath(path, "max_connections"), 1, 100000);
  limits.request_timeout = seconds(j, "request_timeout_s", path, limits.request_timeout, 3600.0);
  limits.idle_timeout = seconds(j, "idle_timeout_s", path, limits.idle_timeout, 86400.0);
  if (j.contains("body_bytes"))
    limits.body_bytes =
        static_cast<std::size_t>(integer(j["body_bytes"], childPath(path, "body_bytes"), 1024, 64 << 20));
  if (j.contains("header_bytes"))
    limits.header_bytes =
        static_cast<std::size_t>(integer(j["header_bytes"], childPath(path, "header_bytes"), 1024, 1 << 20));
  return limits;
}

std::string parseDdsEnclave(const nlohmann::json& j, const std::string& path) {
  onlyMembers(j, {"security"}, path);
  if (!j.contains("security")) return {};
  const std::string sp = childPath(path, "security");
  const nlohmann::json& s = j["security"];
  onlyMembers(s, {"enclave"}, sp);
  const std::string enclave = string(member(s, "enclave", sp), childPath(sp, "enclave"), 4096);
  if (enclave.empty()) throw JsonError(childPath(sp, "enclave"), "must name an enclave directory");
  return enclave;
}

}  // namespace intent::server
