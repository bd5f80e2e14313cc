#pragma once
// Counters the HTTP side keeps (the pipeline's figures travel in its snapshots). Atomics,
// owned by the service and shared by reference: no global registry.

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

#include "pipeline/snapshot.h"

namespace intent::server {

struct ServerMetrics {
  // Responses by status code; codes outside this table count as "other".
  static constexpr std::array<int, 12> kCodes = {101, 200, 202, 400, 401, 404, 405, 413, 426, 500, 503, 0};
  std::array<std::atomic<std::uint64_t>, kCodes.size()> responses{};
  std::atomic<std::int64_t> http_connections{0};
  std::atomic<std::int64_t> stream_clients{0};
  std::atomic<std::uint64_t> stream_messages_sent{0};
  std::atomic<std::uint64_t> stream_messages_replaced{0};  // a newer snapshot took the pending slot
  std::atomic<std::uint64_t> detections_posted{0};
  std::atomic<std::uint64_t> detections_rejected{0};

  void countResponse(int code) {
    std::size_t i = 0;
    while (i + 1 < kCodes.size() && kCodes[i] != code) ++i;
    responses[i].fetch_add(1, std::memory_order_relaxed);
  }
};

// Prometheus text exposition format 0.0.4.
std::string prometheusText(const ServerMetrics& m, const Snapshot* latest);

}  // namespace intent::server
