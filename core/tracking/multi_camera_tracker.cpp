#include "tracking/multi_camera_tracker.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace intent::tracking {

std::uint64_t cameraSeed(std::uint64_t seed, std::string_view id) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bit
  for (const char c : id) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  // splitmix64's finaliser over the site seed and the name: nearby seeds give unrelated streams.
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + h;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

MultiCameraTracker::MultiCameraTracker(const MultiCameraTrackerParams& params, std::vector<TrackedCamera> cameras)
    : params_(params), fusion_(params.fusion) {
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    if (!cameras[c].field_of_view.empty()) fusion_.setFieldOfView(static_cast<int>(c), cameras[c].field_of_view);
    cameras_.push_back({std::move(cameras[c]), std::nullopt, CameraClock(params_.clock)});
  }
}

MultiCameraTracker::Camera& MultiCameraTracker::at(std::size_t camera) {
  if (camera >= cameras_.size())
    throw std::invalid_argument("MultiCameraTracker: no camera " + std::to_string(camera) + " (there are " +
                                std::to_string(cameras_.size()) + ")");
  return cameras_[camera];
}

LocalTracker& MultiCameraTracker::localOf(Camera& cam) {
  if (!cam.local) {
    LocalTrackerParams lp = params_.local;
    lp.seed = cameraSeed(params_.local.seed, cam.spec.id);
    cam.local.emplace(lp);
  }
  return *cam.local;
}

void MultiCameraTracker::addDetections(std::size_t camera, double stamp_s, std::span<const Detection> detections) {
  Camera& cam = at(camera);
  localOf(cam).update(stamp_s, detections);
  fusion_.receive(static_cast<int>(camera), stamp_s, cam.local->belief());
}

void MultiCameraTracker::addFrames(std::span<const CameraFrame> frames, ParallelFor& executor) {
  std::vector<bool> named(cameras_.size(), false);
  for (const CameraFrame& f : frames) {
    localOf(at(f.camera));  // created here, serially: the workers below only step them
    if (named[f.camera])
      throw std::invalid_argument("MultiCameraTracker: camera " + std::to_string(f.camera) + " given twice");
    named[f.camera] = true;
  }
  executor.run(frames.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      cameras_[frames[i].camera].local->update(frames[i].stamp_s, frames[i].detections);
  });
  for (const CameraFrame& f : frames)
    fusion_.receive(static_cast<int>(f.camera), f.stamp_s, cameras_[f.camera].local->belief());
}

void MultiCameraTracker::addBelief(std::size_t camera, double stamp_s, std::span<const BeliefComponent> components) {
  at(camera);
  fusion_.receive(static_cast<int>(camera), stamp_s, components);
}

double MultiCameraTracker::addRemoteBelief(std::size_t camera, double camera_stamp_s, double arrival_site_s,
                                           std::span<const BeliefComponent> components) {
  const double stamp = at(camera).clock.toSite(camera_stamp_s, arrival_site_s);
  fusion_.receive(static_cast<int>(camera), stamp, components);
  return stamp;
}

std::vector<Track> MultiCameraTracker::update(double stamp_s) { return fusion_.update(stamp_s); }

std::span<const BeliefComponent> MultiCameraTracker::localBelief(std::size_t camera) const {
  if (camera >= cameras_.size() || !cameras_[camera].local) return {};
  return cameras_[camera].local->belief();
}

}  // namespace intent::tracking
