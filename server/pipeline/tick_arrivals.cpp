// What reaches the pipeline between two ticks from outside the tick itself: DDS beliefs
// (receiveBelief), DDS robot poses (setRobotPose) and goal sets (setGoals, PUT /v1/goals). Each
// is applied when it arrives, at the last tick's site time, and kept for the next tick's
// inputs; a reprocess applies the recorded ones through the same calls before it advances site
// time, so the pipeline's state before every tick is the live one.

#include "pipeline/pipeline.h"

namespace intent::server {

void Pipeline::takeArrivals(TickInputs& in) {
  in.goals = std::move(arrivals_.goals);
  in.beliefs = std::move(arrivals_.beliefs);
  in.robot_poses = std::move(arrivals_.robot_poses);
  arrivals_.goals.reset();
  arrivals_.beliefs.clear();
  arrivals_.robot_poses.clear();
}

void Pipeline::applyArrivals(const TickInputs& recorded) {
  // A recording of this site names only its cameras and robots: an unknown one throws (a
  // corrupt file), and the runner reports the tick as failed.
  if (recorded.goals) setGoals(*recorded.goals);
  for (const auto& b : recorded.beliefs) receiveBelief(b.camera, b.belief);
  for (const auto& r : recorded.robot_poses) setRobotPose(r.robot, r.position, r.source_stamp_s);
}

}  // namespace intent::server
