#pragma once
// Counters the HTTP side keeps (the pipeline's figures travel in its snapshots; GET /metrics
// renders both, server/http/prometheus_text.h). Atomics, owned by the service and shared by
// reference: no global registry.

#include <array>
#include <atomic>
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace intent::observability {

// A Prometheus histogram of durations in milliseconds, lock-free.
class LatencyHistogram {
 public:
  static constexpr std::array<double, 11> kBucketsMs = {0.5, 1, 2, 5, 10, 20, 50, 100, 250, 500, 1000};

  LatencyHistogram() : LatencyHistogram(kBucketsMs) {}
  // Upper bounds, increasing.
  explicit LatencyHistogram(std::span<const double> bounds_ms)
      : bounds_(bounds_ms.begin(), bounds_ms.end()), counts_(bounds_.size() + 1) {}

  void add(double ms) {
    std::size_t i = 0;
    while (i < bounds_.size() && ms > bounds_[i]) ++i;
    counts_[i].fetch_add(1, std::memory_order_relaxed);  // i == size: only +Inf
    // Microseconds as an integer: atomic<double> has no fetch_add before C++20's library support.
    sum_us_.fetch_add(static_cast<std::uint64_t>(ms * 1000.0), std::memory_order_relaxed);
  }
  void write(std::ostream& out, const char* name) const;

 private:
  std::vector<double> bounds_;
  std::vector<std::atomic<std::uint64_t>> counts_;
  std::atomic<std::uint64_t> sum_us_{0};
};

struct ServerMetrics {
  // Responses by status code; codes outside this table count as "other".
  static constexpr std::array<int, 13> kCodes = {101, 200, 202, 400, 401, 404, 405, 409, 413, 426, 500, 503, 0};
  std::array<std::atomic<std::uint64_t>, kCodes.size()> responses{};
  std::atomic<std::int64_t> http_connections{0};
  std::atomic<std::int64_t> stream_clients{0};
  std::atomic<std::uint64_t> stream_messages_sent{0};
  std::atomic<std::uint64_t> stream_messages_replaced{0};  // a newer snapshot took the pending slot
  std::atomic<std::uint64_t> stream_bytes_sent{0};         // stream message payloads written, all clients
  std::atomic<std::uint64_t> detections_posted{0};
  std::atomic<std::uint64_t> detections_rejected{0};
  // From the tick taking its camera frames to a stream message's write completing.
  LatencyHistogram stream_latency;
  // From outside data reaching the pipeline (a POST accepted, a DDS belief handed over) to the
  // write of the stream message that first carries it completing: what a detector waits for.
  LatencyHistogram arrival_stream_latency;
  // Live pipeline ticks: how long each took (wall time, fine buckets around a 10-30 Hz period),
  // clock ticks that started more than a period after they were due, and clock periods given
  // up when the clock fell more than a second behind (runner/tick_schedule.h).
  static constexpr std::array<double, 17> kTickBucketsMs = {1,  2,  5,  10,  15,  20,  25,  30,  40,
                                                            50, 60, 75, 100, 150, 250, 500, 1000};
  LatencyHistogram tick_duration{kTickBucketsMs};
  std::atomic<std::uint64_t> ticks_late{0};
  std::atomic<std::uint64_t> tick_periods_dropped{0};

  void countResponse(int code) {
    std::size_t i = 0;
    while (i + 1 < kCodes.size() && kCodes[i] != code) ++i;
    responses[i].fetch_add(1, std::memory_order_relaxed);
  }
};

}  // namespace intent::observability
