#pragma once
// The baseline tracker: one constant-velocity Kalman filter per person on the ground plane,
// Hungarian association on distance to the predicted position, delayed birth, deletion after a
// time unseen. PTracking has to beat this on the same detections.

#include <cstdint>
#include <span>
#include <vector>

#include "tracking/cv_kalman.h"
#include "tracking/detection.h"
#include "tracking/track_estimate.h"

namespace intent::tracking {

struct KalmanTrackerParams {
  double acceleration_noise_mps2 = 1.5;  // std of the white acceleration driving the model
  double measurement_noise_m = 0.3;      // std of a foot point, per axis
  double gate_m = 1.5;                   // a detection farther than this from the prediction is not it
  int hits_to_confirm = 2;               // delayed birth: seen this many times before reported
  double max_unseen_s = 1.0;             // deleted after this long without a detection
  double initial_speed_std_mps = 1.5;    // velocity uncertainty of a new track
};

class KalmanTracker {
 public:
  explicit KalmanTracker(const KalmanTrackerParams& params = {});

  // Detections at a stamp (increasing; std::invalid_argument otherwise). Returns the confirmed
  // tracks a detection updated at this stamp.
  std::vector<TrackEstimate> update(double stamp_s, std::span<const Detection> detections);

 private:
  struct Track {
    std::uint64_t id;
    CvKalman filter;
    int hits;
    double born_s, last_seen_s;
  };
  KalmanTrackerParams params_;
  std::vector<Track> tracks_;
  std::uint64_t next_id_ = 1;
  double last_stamp_ = 0.0;
  bool started_ = false;
};

}  // namespace intent::tracking
