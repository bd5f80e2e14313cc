#pragma once
// PTracking for a whole site, the one chain that intentd serves and intent-eval measures: a
// LocalTracker per camera whose detections the site has (in process), the beliefs of camera
// nodes that run their own filter (DDS), and the GlobalFusion of both, with every camera's field
// of view. Data is fed as it arrives, each piece with its camera and stamp; update() fuses what
// has arrived by a site time. Cameras need not share a tick, a rate or a phase: fusion's rules
// (cross-view confirmation, duplicates, miss evidence) look at what each camera's latest belief
// says, and a belief is brought to the fusion's time by its own velocity
// (GlobalFusionParams::belief_speed_std_mps).
//
// Each camera's filter is seeded from the site's seed and the camera's name (cameraSeed), so the
// same camera gets the same random draws in intentd, in a camera node and in intent-eval.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/parallel_for.h"
#include "tracking/camera_clock.h"
#include "tracking/detection.h"
#include "tracking/global_fusion.h"
#include "tracking/local_tracker.h"

namespace intent::tracking {

struct MultiCameraTrackerParams {
  LocalTrackerParams local{};  // every camera's filter; its seed is mixed with the camera's id
  GlobalFusionParams fusion{};
  CameraClockParams clock{};  // remote cameras' stamps into site time
};

struct TrackedCamera {
  std::string id;                   // the site's name for it (seeds its filter)
  std::vector<Vec2> field_of_view;  // the floor it sees, m (ground polygon); empty: unknown
};

// One frame of one camera, for addFrames.
struct CameraFrame {
  std::size_t camera = 0;  // index into the tracker's camera list
  double stamp_s = 0.0;    // site time of the frame's data, s
  std::span<const Detection> detections;
};

// The seed of camera `id`'s filter in a site seeded `seed` (FNV-1a of the id, mixed in).
std::uint64_t cameraSeed(std::uint64_t seed, std::string_view id);

class MultiCameraTracker {
 public:
  // Throws std::invalid_argument for unusable parameters.
  MultiCameraTracker(const MultiCameraTrackerParams& params, std::vector<TrackedCamera> cameras);

  std::size_t cameras() const { return cameras_.size(); }
  // One frame of camera `camera` (index into the constructor's list), its data stamped stamp_s
  // (site time, increasing per camera): the camera's filter steps and its belief goes to fusion.
  void addDetections(std::size_t camera, double stamp_s, std::span<const Detection> detections);
  // The same for several frames of distinct cameras: their filters step on the executor's
  // workers (each has its own particles and generator), then go to fusion in the order given.
  // The result is addDetections called in that order, whatever the executor. Throws
  // std::invalid_argument for a camera out of range or named twice.
  void addFrames(std::span<const CameraFrame> frames, ParallelFor& executor);
  // A camera node's belief, its data already stamped in site time.
  void addBelief(std::size_t camera, double stamp_s, std::span<const BeliefComponent> components);
  // The same, stamped on the camera's own clock: placed in site time by the camera's CameraClock
  // from when it arrived (arrival_site_s, net of any transport delay the sender measured).
  // Returns the site stamp given to it.
  double addRemoteBelief(std::size_t camera, double camera_stamp_s, double arrival_site_s,
                         std::span<const BeliefComponent> components);
  // Fuses what has arrived by stamp_s (increasing). Returns the confirmed tracks likely there.
  std::vector<Track> update(double stamp_s);

  // The last belief of a camera's own filter (empty for a camera node's).
  std::span<const BeliefComponent> localBelief(std::size_t camera) const;
  const std::vector<int>& lastCameras() const { return fusion_.lastCameras(); }

 private:
  struct Camera {
    TrackedCamera spec;
    std::optional<LocalTracker> local;  // created at its first frame of detections
    CameraClock clock;
  };
  Camera& at(std::size_t camera);
  LocalTracker& localOf(Camera& cam);

  MultiCameraTrackerParams params_;
  std::vector<Camera> cameras_;
  GlobalFusion fusion_;
};

}  // namespace intent::tracking
