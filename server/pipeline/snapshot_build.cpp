// A tick's snapshot: the agents with their posteriors and paths, the tracks, the cameras'
// status, the stage latencies and, on a live demo site, the accuracy against the simulated truth;
// serialised once, here, before it is published.

#include <algorithm>
#include <map>

#include "metrics/nearest_pairs.h"
#include "pipeline/pipeline.h"
#include "snapshot/snapshot_json.h"

namespace intent::server {

SnapshotPtr Pipeline::buildSnapshot(double stamp, bool inference_tick) {
  auto s = std::make_shared<Snapshot>();
  s->tick = ++snapshots_;
  s->inputs_taken = inputs_taken_;
  s->arrived = tick_arrived_at_;
  s->stamp_s = stamp;
  s->inference_stamp_s = inference_stamp_;
  s->goals = site_.goals;

  std::map<std::uint64_t, const tracking::Track*> track_of;
  for (const auto& t : tracks_) track_of[t.id] = &t;
  std::map<std::uint64_t, const inference::PredictedPath*> path_of;
  for (const auto& p : inference_->paths()) path_of[p.id] = &p;
  std::map<std::uint64_t, FleetRobotView> external_of;
  for (auto& r : fleet_->posedRobots())
    if (r.source == "dds") external_of[external_ids_.at(r.id)] = std::move(r);
  std::map<std::uint64_t, const RobotInput*> robot_of;
  for (const auto& r : robots_) robot_of[kRobotIdBase + r.body] = &r;

  for (const auto& b : inference_->inference().beliefs()) {
    const auto id = agent_ids_.find(b.id);
    if (id == agent_ids_.end()) continue;
    AgentView a;
    a.id = id->second;
    a.robot = b.id >= kRobotIdBase;
    if (const auto t = track_of.find(b.id); t != track_of.end()) {
      a.position = t->second->position_m;
      a.velocity = t->second->velocity_mps;
      a.covariance = t->second->covariance_m2;
    } else if (const auto r = robot_of.find(b.id); r != robot_of.end()) {
      a.position = r->second->position;
      a.velocity = r->second->velocity;
      a.command = r->second->command;
      a.covariance = {1e-4, 0.0, 1e-4};  // a robot's own localisation, about a centimetre
    } else if (const auto e = external_of.find(b.id); e != external_of.end()) {
      a.position = e->second.position;
      a.velocity = e->second.velocity;
      a.covariance = {1e-4, 0.0, 1e-4};
    } else {
      continue;  // between inference ticks: a person whose track fusion has dropped since
    }
    a.posterior = b.posterior;
    a.most_likely_goal = site_.goals[b.most_likely].id;
    a.expected_time_to_goal_s = b.expected_time_to_goal_s;
    if (const auto p = path_of.find(b.id); p != path_of.end()) a.predicted_path = p->second->positions;
    s->agents.push_back(a);
  }
  // The history is of posteriors: it grows when inference updates them, not when a snapshot
  // republishes them with newer tracks.
  if (inference_tick) history_.update(stamp, s->agents);
  s->history = history_.entries();

  for (const auto& t : tracks_) s->tracks.push_back({t.id, t.position_m, t.velocity_mps, t.covariance_m2, t.age_s});

  s->cameras = cameraViews(stamp);

  s->latencies = {detections_ms_.summary("detections"), local_ms_.summary("local_tracking"),
                  fusion_ms_.summary("fusion"),         inference_ms_.summary("inference"),
                  prediction_ms_.summary("prediction"), snapshot_ms_.summary("snapshot")};
  s->inference_refusals = inference_refusals_;
  s->prediction_refusals = prediction_refusals_;
  // Against the truth as it is at inference ticks, so that the cumulative figure counts each
  // inference once (the world does not move between clock ticks anyway).
  if (inference_tick) measureAccuracy(accuracy_, s->agents);
  s->accuracy = accuracy_;
  serialise(*s, *executor_);
  return s;
}

std::vector<CameraView> Pipeline::cameraViews(double stamp) const {
  std::vector<CameraView> views;
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    const CameraState& cam = cameras_[c];
    CameraView v;
    v.id = site_.cameras[c].id;
    v.source = cameraKindName(site_.cameras[c].source);
    v.live = cam.last_data_s && stamp - *cam.last_data_s <= site_.params.camera_stale_after_s;
    const double window = std::min(kRateWindow_s, stamp);
    v.rate_hz = window > 0.0 ? static_cast<double>(cam.frames_s.size()) / window : 0.0;
    v.last_stamp_s = cam.last_source_stamp_s;
    v.last_detections = cam.last_detections;
    views.push_back(v);
  }
  return views;
}

void Pipeline::measureAccuracy(Accuracy& acc, const std::vector<AgentView>& agents) {
  acc = Accuracy{};
  if (!world_ || reprocessing_) return;  // recorded inputs carry no truth
  acc.available = true;
  std::vector<metrics::GoalLabelledPoint> truth, people;
  for (const auto& b : world_->bodies())
    if (!b.robot) truth.push_back({b.position, world_->goals()[b.goal].id});
  for (const auto& a : agents)
    if (!a.robot) people.push_back({a.position, a.most_likely_goal});
  const metrics::InstantGoalAccuracy now = metrics::measureGoalAccuracy(truth, people, {kAccuracyGate_m});
  acc.truth_people = now.truth;
  acc.matched_people = now.matched;
  acc.mean_position_error_m = now.mean_position_error_m;
  acc.goal_accuracy = now.goal_accuracy;
  goal_samples_ += now.matched;
  goal_hits_ += now.goal_hits;
  acc.goal_samples = goal_samples_;
  acc.goal_accuracy_cumulative =
      goal_samples_ ? static_cast<double>(goal_hits_) / static_cast<double>(goal_samples_) : 0.0;
}

}  // namespace intent::server
