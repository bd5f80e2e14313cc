#pragma once
// What one HTTP connection may cost the server: sizes, times and how many at once. Defaults
// here; a site file's "http" object overrides them (schemas/site.schema.json).

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace intent::server {

struct HttpLimits {
  std::size_t body_bytes = 64 * 1024;   // larger bodies get 413
  std::size_t header_bytes = 8 * 1024;  // larger headers get 431
  // From a request's first byte (or the TLS handshake's) to its last: a client trickling bytes
  // (slowloris) is closed when this runs out, however often it sends.
  std::chrono::milliseconds request_timeout{10'000};
  // A connection with no request started for this long is closed (before the first request and
  // between keep-alive requests).
  std::chrono::milliseconds idle_timeout{30'000};
  std::int64_t max_connections = 1024;  // HTTP connections open at once; more are closed at accept
};

}  // namespace intent::server
