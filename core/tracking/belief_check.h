#pragma once
// Whether a belief from another process may be fused. A camera on another host is outside our
// control: a bug, a version skew or a hostile sender must cost one dropped message, never a
// wrong track, a NaN spreading through fusion or a stall. Pure checks, no I/O.

#include <cstddef>

#include "tracking/messages.h"

namespace intent::tracking {

struct BeliefLimits {
  std::size_t max_components = 256;   // per belief; a camera sees far fewer people than this
  double max_variance_m2 = 1e4;       // per axis; a 100 m standard deviation says nothing
  double max_abs_coordinate_m = 1e4;  // no site is 10 km across
  double max_speed_mps = 20.0;        // people and robots, with margin
};

enum class BeliefFault {
  kNone,
  kVersion,            // a layout this code does not understand
  kTooManyComponents,  // more than max_components
  kNonFinite,          // NaN or infinity anywhere
  kWeight,             // a weight outside (0, 1]
  kCovariance,         // not positive definite, or larger than max_variance_m2
  kOutOfRange,         // a position or velocity beyond the limits
};

// A short name for metrics labels ("version", "components", ...); "none" for kNone.
const char* faultName(BeliefFault fault);

// Checked before a belief is built from a message, so a huge one is refused unread.
BeliefFault checkComponentCount(std::size_t components, const BeliefLimits& limits = {});
// The first fault found, kNone when the belief may be fused.
BeliefFault checkBelief(const Belief& belief, const BeliefLimits& limits = {});

}  // namespace intent::tracking
