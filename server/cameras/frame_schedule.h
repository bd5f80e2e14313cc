#pragma once
// When a camera read on the clock gives a frame: frame k is due at site time k / rate_hz and is
// given at the first clock tick at or after that, once. The camera's one rate (the site's
// rate_hz) is what drives it; the clock only decides when the pipeline looks. A camera as fast
// as the clock gives a frame every tick; the site refuses one faster (site/camera_config.h).

#include <cmath>
#include <cstdint>
#include <optional>

namespace intent::server {

class FrameSchedule {
 public:
  explicit FrameSchedule(double rate_hz) : rate_hz_(rate_hz) {}

  // The frame number due at site time stamp_s (s) when it has not been given yet, else nullopt.
  std::optional<std::uint64_t> due(double stamp_s) {
    // k / rate * rate may round to just below k.
    const auto k = static_cast<std::uint64_t>(std::floor(stamp_s * rate_hz_ + 1e-9));
    if (any_ && last_ == k) return std::nullopt;
    any_ = true;
    last_ = k;
    return k;
  }
  double rateHz() const { return rate_hz_; }

 private:
  double rate_hz_;
  // The last frame given, once any was (two fields, not an optional: g++ 12 misreports
  // -Wmaybe-uninitialized on the optional's comparison).
  bool any_ = false;
  std::uint64_t last_ = 0;
};

}  // namespace intent::server
