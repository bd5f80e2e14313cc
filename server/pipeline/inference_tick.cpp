// An inference tick's inference and prediction: the agents (external robots as their poses say,
// fused tracks that are not on one, the demo world's robots), then core's InferenceStage (their
// goal posteriors and one joint HRVO rollout of everyone's predicted path), the code and rules
// `intent-eval paths` replays.

#include <chrono>

#include "pipeline/pipeline.h"

namespace intent::server {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

void Pipeline::runInference(double stamp) {
  auto t0 = Clock::now();
  std::vector<inference::ObservedAgent> observed;
  agent_ids_.clear();
  // An external robot as its poses say: where it is and the velocity measured from them.
  for (const auto& r : fleet_->freshRobots(stamp)) {
    if (r.source != "dds") continue;  // the demo world's come from the world (robots_)
    const std::uint64_t id = external_ids_.at(r.id);
    observed.push_back({id, r.position, r.velocity});
    agent_ids_[id] = r.id;
  }
  for (const auto& t : tracks_) {
    // A camera sees the robot too: the track on it is the robot (whose pose is known better),
    // not another person.
    if (fleet_->onRobot(t.position_m, stamp, "dds")) continue;
    observed.push_back({t.id, t.position_m, t.velocity_mps});
    std::string id = "p";  // appended, not concatenated: g++ 12 misreports -Wrestrict on the latter
    id += std::to_string(t.id);
    agent_ids_[t.id] = std::move(id);
  }
  for (const auto& r : robots_) {
    const std::uint64_t id = kRobotIdBase + r.body;
    observed.push_back({id, r.position, r.velocity});
    agent_ids_[id] = r.id;
  }
  inference_stamp_ = stamp;
  // Inputs come from our own tracker, so a refusal would be a bug upstream; it must still not
  // take the service down: this tick then has no new beliefs, and the refusal is counted.
  if (!inference_->infer(stamp, observed, *executor_)) ++inference_refusals_;
  inference_ms_.add(msSince(t0));

  t0 = Clock::now();
  if (!inference_->predict(*executor_)) ++prediction_refusals_;
  prediction_ms_.add(msSince(t0));
}

}  // namespace intent::server
