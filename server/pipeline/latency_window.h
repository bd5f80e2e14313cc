#pragma once
// The recent run times of one pipeline stage: last, mean and max over a fixed window, so a
// stall shows in /metrics for a while after it happened instead of being averaged away.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "snapshot/snapshot.h"

namespace intent::server {

class LatencyWindow {
 public:
  static constexpr std::size_t kWindow = 100;  // runs

  void add(double ms) {
    window_[next_] = ms;
    next_ = (next_ + 1) % kWindow;
    if (filled_ < kWindow) ++filled_;
    last_ = ms;
    ++runs_;
  }

  StageLatency summary(const char* stage) const {
    StageLatency s;
    s.stage = stage;
    s.last_ms = last_;
    s.runs = runs_;
    double sum = 0.0;
    for (std::size_t i = 0; i < filled_; ++i) {
      sum += window_[i];
      if (window_[i] > s.max_ms) s.max_ms = window_[i];
    }
    s.mean_ms = filled_ ? sum / static_cast<double>(filled_) : 0.0;
    return s;
  }

 private:
  std::array<double, kWindow> window_{};
  std::size_t next_ = 0, filled_ = 0;
  double last_ = 0.0;
  std::uint64_t runs_ = 0;
};

// A stage's run time so far, ms (steady clock).
inline double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace intent::server
