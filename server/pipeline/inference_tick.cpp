// An inference tick's inference and prediction: the agents (external robots as their poses say,
// fused tracks that are not on one, the demo world's robots), their goal posteriors, and one
// joint HRVO rollout toward everyone's most likely goal.

#include <chrono>
#include <stdexcept>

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
  try {
    inference_->update(stamp, observed, *executor_);
  } catch (const std::invalid_argument&) {
    ++inference_refusals_;
  }
  inference_ms_.add(msSince(t0));

  t0 = Clock::now();
  paths_.clear();
  if (site_.params.prediction_horizon_s > 0.0 && !inference_->beliefs().empty()) {
    inference::PredictionParams pp{site_.params.prediction_horizon_s, site_.params.prediction_step_s};
    try {
      paths_ = inference::predictPaths(*inference_, pp, *executor_);
    } catch (const std::invalid_argument&) {
      ++prediction_refusals_;
    }
  }
  prediction_ms_.add(msSince(t0));
}

}  // namespace intent::server
