#include "pipeline/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace intent::server {

namespace {

using Clock = std::chrono::steady_clock;

// The fitted parameters the site names (intent-eval fit), as intent-eval goals measures them;
// otherwise the defaults with the site's switching rate.
inference::InferenceParams inferenceParams(const SiteConfig& site) {
  if (site.inference.params) return *site.inference.params;
  inference::InferenceParams p;
  p.goal_switch_rate_per_s = site.params.goal_switch_rate_per_s;
  return p;
}

// The site's horizon and spacing; the rest is core's served path model (prediction.h).
inference::PredictionParams predictionParams(const SiteConfig& site) {
  inference::PredictionParams p;
  p.horizon_s = site.params.prediction_horizon_s;
  p.step_s = site.params.prediction_step_s;
  return p;
}

}  // namespace

Pipeline::Pipeline(SiteConfig site) : site_(std::move(site)), history_(site_.params.history_length) {
  const double ratio = site_.rates.tracking_hz / site_.rates.inference_hz;
  ticks_per_inference_ = static_cast<std::uint64_t>(std::max(1.0, std::round(ratio)));

  std::uint64_t seed = site_.simulation.seed;
  for (std::size_t c = 0; c < site_.cameras.size(); ++c) {
    CameraState state;
    ++seed;  // once a camera's filter's; now tracking::cameraSeed's, kept so that simulated cameras draw as before
    state.source = makeCameraSource(site_.cameras[c], c, seed);
    cameras_.push_back(std::move(state));
  }
  // One chain for the site, as intent-eval runs it: where each camera sees the floor, so that
  // fusion can confirm a person across views and weigh a camera's miss as evidence of absence
  // only where it looks.
  tracking::MultiCameraTrackerParams tp;
  tp.local.seed = site_.simulation.seed;
  tp.fusion.gate_sigma = site_.params.fusion_gate_sigma;
  std::vector<tracking::TrackedCamera> tracked;
  for (const auto& cam : site_.cameras) tracked.push_back({cam.id, cameraFootprint(cam)});
  tracking_.emplace(tp, std::move(tracked));

  if (site_.simulation.enabled) {
    sim::DemoWorldParams wp;
    wp.people = site_.simulation.people;
    wp.robots = simulatedRobots(site_);
    if (!site_.robots.empty()) {
      wp.robot_radius_m = site_.robots.front().radius_m;
      wp.robot_speed_mps = site_.robots.front().speed_mps;
    }
    wp.time_step_s = 1.0 / site_.rates.tracking_hz;
    wp.seed = site_.simulation.seed;
    world_.emplace(site_.floor, site_.goals, site_.walls, wp);
  }
  inference_ =
      std::make_unique<inference::InferenceStage>(site_.goals, inferenceParams(site_), predictionParams(site_));
  fleet_ = std::make_shared<RobotFleet>(site_);
  // External robots take ids after the simulated world's bodies, so the two never meet.
  std::uint64_t next_robot = kRobotIdBase + (std::uint64_t{1} << 32);
  for (const auto& r : site_.robots)
    if (r.source == "dds") external_ids_[r.id] = next_robot++;
}

bool Pipeline::receiveBelief(std::size_t camera, const tracking::Belief& belief) {
  if (camera >= cameras_.size()) throw std::invalid_argument("no such camera");
  if (arrivals_.beliefs.size() >= kMaxArrivalsPerTick) return false;
  CameraState& cam = cameras_[camera];
  cam.last_source_stamp_s = belief.stamp_s;
  cam.noteFrame(time(), belief.components.size());
  cam.forgetOldFrames(time());
  arrivals_.beliefs.push_back({camera, belief});
  arrived_ = true;
  return true;
}

bool Pipeline::setRobotPose(const std::string& robot, Vec2 position_m, std::optional<double> source_stamp_s) {
  if (external_ids_.count(robot) == 0) throw std::invalid_argument("no such external robot '" + robot + "'");
  if (arrivals_.robot_poses.size() >= kMaxArrivalsPerTick) return false;
  if (!fleet_->observePose(robot, position_m, time(), source_stamp_s)) return false;
  arrivals_.robot_poses.push_back({robot, position_m, fleet_->velocity(robot), source_stamp_s});
  return true;
}

bool Pipeline::post(PostedDetections d) {
  if (d.camera >= cameras_.size()) throw std::invalid_argument("no such camera");
  CameraState& cam = cameras_[d.camera];
  if (cam.pending.size() + d.points_m.size() > kMaxPendingPoints) return false;
  for (const Vec2& p : d.points_m) {
    tracking::Detection det;
    det.camera = static_cast<int>(d.camera);
    det.ground_m = p;
    det.score = 1.0;
    cam.pending.push_back(det);
  }
  cam.posted = true;
  cam.last_source_stamp_s = d.stamp_s;
  arrived_ = true;
  return true;
}

void Pipeline::noteArrival(std::chrono::steady_clock::time_point at) {
  if (!arrived_at_ || at < *arrived_at_) arrived_at_ = at;
}

void Pipeline::setGoals(std::vector<inference::Goal> goals) {
  // Construct first: a bad set throws here and the running inference is untouched.
  auto fresh = std::make_unique<inference::InferenceStage>(goals, inferenceParams(site_), predictionParams(site_));
  inference_ = std::move(fresh);
  site_.goals = std::move(goals);
  history_.clear();
  arrivals_.goals = site_.goals;  // a second change before the next tick supersedes this one
}

SnapshotPtr Pipeline::tick() {
  // From the count, not by adding periods: the clock's stamps are exact multiples, whatever
  // arrival ticks came between.
  ++clock_ticks_;
  return liveTick(static_cast<double>(clock_ticks_) / site_.rates.tracking_hz, true);
}

SnapshotPtr Pipeline::tickOnArrival(double stamp_s) {
  if (!betweenTicks(stamp_s))
    throw std::invalid_argument("Pipeline::tickOnArrival: stamp " + std::to_string(stamp_s) +
                                " s is not between the last tick's (" + std::to_string(stamp_) +
                                " s) and the next clock tick's (" + std::to_string(nextClockStamp()) + " s)");
  return liveTick(stamp_s, false);
}

bool Pipeline::betweenTicks(double stamp_s) const {
  return std::isfinite(stamp_s) && stamp_s > stamp_ && stamp_s < nextClockStamp();
}

SnapshotPtr Pipeline::liveTick(double stamp_s, bool on_clock) {
  ++ticks_;
  stamp_ = stamp_s;
  const auto t0 = Clock::now();
  inputs_taken_ = t0;
  TickInputs in = gatherInputs(stamp_, on_clock);
  takeArrivals(in);
  detections_ms_.add(msSince(t0));
  return process(std::move(in));
}

SnapshotPtr Pipeline::tick(TickInputs in) {
  double stamp = in.stamp_s;
  if (in.on_clock) {
    stamp = static_cast<double>(clock_ticks_ + 1) / site_.rates.tracking_hz;
  } else if (!betweenTicks(stamp)) {
    throw std::invalid_argument("recorded arrival tick " + std::to_string(in.tick) + " at " + std::to_string(stamp) +
                                " s is not between the last tick and the next clock tick");
  }
  applyArrivals(in);  // before site time advances, as they arrived live
  ++ticks_;
  if (in.on_clock) {
    ++clock_ticks_;
    robots_ = in.robots;
  }
  stamp_ = stamp;
  reprocessing_ = true;
  images_.clear();
  commands_.clear();
  // What arrives live during a reprocess is not part of the recording.
  arrived_ = false;
  arrived_at_.reset();
  tick_arrived_at_.reset();
  const auto t0 = Clock::now();
  inputs_taken_ = t0;
  in.tick = ticks_;
  in.stamp_s = stamp;
  in.cameras.resize(cameras_.size());
  takeArrivals(in);  // the ones just applied (and any that arrived meanwhile), for a new recording
  // The same camera bookkeeping as a live frame, so that camera status replays too.
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    CameraState& cam = cameras_[c];
    if (in.cameras[c].has_frame) {
      if (in.cameras[c].source_stamp_s) cam.last_source_stamp_s = in.cameras[c].source_stamp_s;
      cam.noteFrame(stamp, in.cameras[c].detections.size());
    }
    cam.forgetOldFrames(stamp);
  }
  detections_ms_.add(msSince(t0));
  return process(std::move(in));
}

// Each source's due frame, read in parallel: each has its own generator, files and state, so
// the frames are the same on any executor. A frames camera's file that does not decode throws:
// this tick fails (logged by the runner), the next frame goes on.
void Pipeline::readSources(double stamp, const std::vector<Vec2>& people, TickInputs& in) {
  std::vector<std::optional<SourceFrame>> read(cameras_.size());
  std::vector<std::exception_ptr> failed(cameras_.size());
  executor_->run(cameras_.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      if (!cameras_[c].source) continue;
      try {
        read[c] = cameras_[c].source->read(stamp, people);
      } catch (...) {
        failed[c] = std::current_exception();  // rethrown below, on the pipeline thread
      }
    }
  });
  for (const auto& f : failed)
    if (f) std::rethrow_exception(f);
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    if (!read[c]) continue;
    CameraState& cam = cameras_[c];
    CameraInput& frame = in.cameras[c];
    frame.detections = std::move(read[c]->detections);
    frame.has_frame = true;
    cam.last_source_stamp_s = read[c]->source_stamp_s;
    cam.noteFrame(stamp, frame.detections.size());
    if (read[c]->image) images_.push_back(std::move(*read[c]->image));
  }
}

TickInputs Pipeline::gatherInputs(double stamp, bool on_clock) {
  images_.clear();
  commands_.clear();
  TickInputs in;
  in.tick = ticks_;
  in.stamp_s = stamp;
  in.on_clock = on_clock;
  in.arrived = arrived_;
  arrived_ = false;
  tick_arrived_at_ = arrived_at_;
  arrived_at_.reset();
  std::vector<Vec2> people;
  // The world and the cameras read on site time move with the clock only: an arrival tick
  // takes in what arrived and nothing else.
  if (on_clock) commandRobots();
  if (on_clock && world_) {
    world_->step();
    for (const auto& b : world_->bodies()) {
      if (!b.robot) people.push_back(b.position);
      else in.robots.push_back({b.index, robotId(b.index), b.position, b.velocity, commandTo(robotId(b.index))});
    }
  }
  if (on_clock) robots_ = in.robots;
  in.cameras.resize(cameras_.size());
  if (on_clock) readSources(stamp, people, in);
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    CameraState& cam = cameras_[c];
    CameraInput& frame = in.cameras[c];
    if (cam.posted) {
      // Merged into the camera's frame of this tick: the same bookkeeping as a reprocess of it.
      if (!frame.has_frame) cam.frames_s.push_back(stamp);
      frame.detections.insert(frame.detections.end(), cam.pending.begin(), cam.pending.end());
      cam.pending.clear();
      cam.posted = false;
      frame.has_frame = true;
      cam.last_data_s = stamp;
      cam.last_detections = frame.detections.size();
    }
    frame.source_stamp_s = cam.last_source_stamp_s;
    cam.forgetOldFrames(stamp);
  }
  return in;
}

SnapshotPtr Pipeline::process(TickInputs in) {
  inputs_ = std::move(in);
  const double stamp = inputs_.stamp_s;
  auto t0 = Clock::now();
  // A camera node's beliefs arrived by this tick: on its camera's clock, placed in site time by
  // when they arrived (this tick's stamp), in arrival order.
  for (const auto& b : inputs_.beliefs)
    tracking_->addRemoteBelief(b.camera, b.belief.stamp_s, stamp, b.belief.components);
  // Each camera's filter has its own particles and generator: stepped in parallel, fused in
  // camera order (MultiCameraTracker::addFrames).
  std::vector<tracking::CameraFrame> frames;
  for (std::size_t c = 0; c < cameras_.size(); ++c)
    if (inputs_.cameras[c].has_frame) frames.push_back({c, stamp, inputs_.cameras[c].detections});
  tracking_->addFrames(frames, *executor_);
  local_ms_.add(msSince(t0));

  t0 = Clock::now();
  tracks_ = tracking_->update(stamp);
  fusion_ms_.add(msSince(t0));

  // Inference keeps the clock's cadence: its likelihood compares velocities one inference step
  // apart (docs/server.md, "Ticks on arrival"). A tick that took arrived data publishes anyway,
  // so the new tracks go out at once.
  const bool inference_tick = inputs_.on_clock && clock_ticks_ % ticks_per_inference_ == 0;
  if (inference_tick) runInference(stamp);
  if (!inference_tick && !inputs_.arrived) return nullptr;
  t0 = Clock::now();
  auto snapshot = buildSnapshot(stamp, inference_tick);
  snapshot_ms_.add(msSince(t0));
  return snapshot;
}

std::string Pipeline::robotId(std::size_t body) const {
  const std::size_t r = body - site_.simulation.people;
  std::size_t simulated = 0;
  for (const auto& robot : site_.robots)
    if (robot.source == "simulated" && simulated++ == r) return robot.id;
  std::string id = "robot-";  // appended, not concatenated: g++ 12 misreports -Wrestrict on the latter
  id += std::to_string(r);
  return id;
}

}  // namespace intent::server
