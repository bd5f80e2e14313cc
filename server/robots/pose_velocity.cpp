#include "robots/pose_velocity.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace intent::server {

PoseVelocity::PoseVelocity(PoseVelocityParams params) : params_(params) {
  if (!(params_.min_span_s > 0.0) || !std::isfinite(params_.min_span_s))
    throw std::invalid_argument("PoseVelocityParams.min_span_s must be > 0, not " + std::to_string(params_.min_span_s));
  if (!(params_.max_span_s > params_.min_span_s) || !std::isfinite(params_.max_span_s))
    throw std::invalid_argument("PoseVelocityParams.max_span_s must be finite and > min_span_s, not " +
                                std::to_string(params_.max_span_s));
}

bool PoseVelocity::add(double stamp_s, Vec2 position_m) {
  if (!poses_.empty()) {
    if (stamp_s < poses_.back().stamp_s) return false;
    if (stamp_s == poses_.back().stamp_s) {
      poses_.back().position_m = position_m;
      return true;
    }
  }
  poses_.push_back({stamp_s, position_m});
  while (poses_.front().stamp_s < stamp_s - params_.max_span_s) poses_.pop_front();
  return true;
}

Vec2 PoseVelocity::velocity() const {
  if (poses_.size() < 2) return {};
  const Pose& newest = poses_.back();
  // The newest earlier pose at least min_span_s older: the shortest interval that is not noise.
  for (auto it = poses_.rbegin() + 1; it != poses_.rend(); ++it) {
    const double span = newest.stamp_s - it->stamp_s;
    if (span >= params_.min_span_s) return (newest.position_m - it->position_m) / span;
  }
  return {};
}

std::optional<Vec2> PoseVelocity::position() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.back().position_m;
}

std::optional<double> PoseVelocity::stamp() const {
  if (poses_.empty()) return std::nullopt;
  return poses_.back().stamp_s;
}

}  // namespace intent::server
