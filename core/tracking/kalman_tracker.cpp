#include "tracking/kalman_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/hungarian.h"

namespace intent::tracking {

KalmanTracker::KalmanTracker(const KalmanTrackerParams& params) : params_(params) {
  if (!(params_.measurement_noise_m > 0) || !(params_.gate_m > 0) || params_.hits_to_confirm < 1 ||
      !(params_.max_unseen_s >= 0) || !(params_.acceleration_noise_mps2 >= 0))
    throw std::invalid_argument("KalmanTrackerParams: noises and gate must be > 0, hits_to_confirm >= 1");
}

std::vector<TrackEstimate> KalmanTracker::update(double stamp_s, std::span<const Detection> detections) {
  if (!std::isfinite(stamp_s) || (started_ && !(stamp_s > last_stamp_)))
    throw std::invalid_argument("KalmanTracker::update: stamp " + std::to_string(stamp_s) + " does not advance");
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;
  last_stamp_ = stamp_s;
  started_ = true;
  for (Track& t : tracks_) t.filter.predict(dt, params_.acceleration_noise_mps2);

  // Associate: minimum total distance, pairs beyond the gate never.
  const std::size_t nt = tracks_.size(), nd = detections.size();
  std::vector<int> track_of_detection(nd, -1);
  std::vector<double> distance(nt * nd);
  for (std::size_t i = 0; i < nt; ++i)
    for (std::size_t j = 0; j < nd; ++j)
      distance[i * nd + j] = norm(detections[j].ground_m - tracks_[i].filter.position());
  const std::vector<int> assign = metrics::gatedAssignment(distance, nt, nd, params_.gate_m);
  for (std::size_t i = 0; i < nt; ++i)
    if (assign[i] >= 0) track_of_detection[static_cast<std::size_t>(assign[i])] = static_cast<int>(i);
  const double r = params_.measurement_noise_m * params_.measurement_noise_m;
  const Covariance2 measurement{r, 0.0, r};
  std::vector<bool> updated(nt, false);
  for (std::size_t j = 0; j < nd; ++j) {
    const int i = track_of_detection[j];
    if (i < 0) continue;
    Track& t = tracks_[static_cast<std::size_t>(i)];
    t.filter.correct(detections[j].ground_m, measurement);
    ++t.hits;
    t.last_seen_s = stamp_s;
    updated[static_cast<std::size_t>(i)] = true;
  }
  std::vector<TrackEstimate> out;
  for (std::size_t i = 0; i < nt; ++i) {
    const Track& t = tracks_[i];
    if (!updated[i] || t.hits < params_.hits_to_confirm) continue;
    const Covariance2 c = t.filter.positionCovariance();
    out.push_back({t.id, t.filter.position(), t.filter.velocity(), c.xx, c.xy, c.yy, stamp_s - t.born_s});
  }
  // Births from unmatched detections; deaths of long-unseen tracks.
  for (std::size_t j = 0; j < nd; ++j) {
    if (track_of_detection[j] >= 0) continue;
    tracks_.push_back({next_id_++,
                       CvKalman::start(detections[j].ground_m, measurement, {}, params_.initial_speed_std_mps), 1,
                       stamp_s, stamp_s});
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp_s - t.last_seen_s > params_.max_unseen_s; }),
                tracks_.end());
  return out;
}

}  // namespace intent::tracking
