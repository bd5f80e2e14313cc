#include "tracking/belief_check.h"

#include <cmath>

namespace intent::tracking {

namespace {

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

const char* faultName(BeliefFault fault) {
  switch (fault) {
    case BeliefFault::kNone:
      return "none";
    case BeliefFault::kVersion:
      return "version";
    case BeliefFault::kTooManyComponents:
      return "components";
    case BeliefFault::kNonFinite:
      return "non_finite";
    case BeliefFault::kWeight:
      return "weight";
    case BeliefFault::kCovariance:
      return "covariance";
    case BeliefFault::kOutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

BeliefFault checkComponentCount(std::size_t components, const BeliefLimits& limits) {
  return components > limits.max_components ? BeliefFault::kTooManyComponents : BeliefFault::kNone;
}

BeliefFault checkBelief(const Belief& belief, const BeliefLimits& limits) {
  if (belief.version != kBeliefVersion) return BeliefFault::kVersion;
  if (const auto f = checkComponentCount(belief.components.size(), limits); f != BeliefFault::kNone) return f;
  if (!std::isfinite(belief.stamp_s)) return BeliefFault::kNonFinite;
  for (const BeliefComponent& c : belief.components) {
    const auto& g = c.gaussian;
    const auto& s = g.covariance;
    if (!std::isfinite(g.weight) || !finite(g.mean) || !finite(c.velocity_mps) || !std::isfinite(s.xx) ||
        !std::isfinite(s.xy) || !std::isfinite(s.yy))
      return BeliefFault::kNonFinite;
    // A normalised sum may round just above 1.
    if (!(g.weight > 0.0 && g.weight <= 1.0 + 1e-6)) return BeliefFault::kWeight;
    // Positive definite: both diagonal entries and the determinant positive.
    if (!(s.xx > 0.0 && s.yy > 0.0 && s.determinant() > 0.0)) return BeliefFault::kCovariance;
    if (s.xx > limits.max_variance_m2 || s.yy > limits.max_variance_m2) return BeliefFault::kCovariance;
    if (std::abs(g.mean.x) > limits.max_abs_coordinate_m || std::abs(g.mean.y) > limits.max_abs_coordinate_m ||
        norm(c.velocity_mps) > limits.max_speed_mps)
      return BeliefFault::kOutOfRange;
  }
  return BeliefFault::kNone;
}

}  // namespace intent::tracking
