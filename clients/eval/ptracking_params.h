#pragma once
// Everything that sets up PTracking in intent-eval's runs: the foot points' uncertainty (how
// detections become ground measurements), each camera's local filter and the global fusion.
// The defaults are the project's; every setup and site uses the same ones.

#include "tracking/global_fusion.h"
#include "tracking/local_tracker.h"
#include "vision/foot_uncertainty.h"

namespace intent::eval_cli {

struct PTrackingParams {
  vision::FootUncertaintyParams foot{};
  tracking::LocalTrackerParams local{};
  tracking::GlobalFusionParams fusion{};
};

}  // namespace intent::eval_cli
