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

void KalmanTracker::predict(Track& t, double dt) const {
  // x' = F x, P' = F P F^T + Q, F = [I dt I; 0 I], Q from white acceleration.
  t.x[0] += dt * t.x[2];
  t.x[1] += dt * t.x[3];
  double f[16] = {1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1};
  double fp[16] = {}, fpft[16] = {};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) fp[i * 4 + j] += f[i * 4 + k] * t.p[k * 4 + j];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) fpft[i * 4 + j] += fp[i * 4 + k] * f[j * 4 + k];
  const double q = params_.acceleration_noise_mps2 * params_.acceleration_noise_mps2;
  const double dt2 = dt * dt, dt3 = dt2 * dt / 2.0, dt4 = dt2 * dt2 / 4.0;
  fpft[0] += q * dt4;  fpft[2] += q * dt3;  fpft[8] += q * dt3;  fpft[10] += q * dt2;
  fpft[5] += q * dt4;  fpft[7] += q * dt3;  fpft[13] += q * dt3; fpft[15] += q * dt2;
  std::copy(fpft, fpft + 16, t.p);
}

void KalmanTracker::correct(Track& t, Vec2 z) const {
  // H = [I 0]; S = P_pp + R; K = P H^T S^-1.
  const double r = params_.measurement_noise_m * params_.measurement_noise_m;
  const double s00 = t.p[0] + r, s01 = t.p[1], s10 = t.p[4], s11 = t.p[5] + r;
  const double det = s00 * s11 - s01 * s10;
  const double i00 = s11 / det, i01 = -s01 / det, i10 = -s10 / det, i11 = s00 / det;
  double k[8];  // 4x2
  for (int i = 0; i < 4; ++i) {
    k[i * 2 + 0] = t.p[i * 4 + 0] * i00 + t.p[i * 4 + 1] * i10;
    k[i * 2 + 1] = t.p[i * 4 + 0] * i01 + t.p[i * 4 + 1] * i11;
  }
  const double y0 = z.x - t.x[0], y1 = z.y - t.x[1];
  for (int i = 0; i < 4; ++i) t.x[i] += k[i * 2] * y0 + k[i * 2 + 1] * y1;
  double p[16];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p[i * 4 + j] = t.p[i * 4 + j] - (k[i * 2] * t.p[0 * 4 + j] + k[i * 2 + 1] * t.p[1 * 4 + j]);
  std::copy(p, p + 16, t.p);
}

std::vector<TrackEstimate> KalmanTracker::update(double stamp_s, std::span<const Detection> detections) {
  if (!std::isfinite(stamp_s) || (started_ && !(stamp_s > last_stamp_)))
    throw std::invalid_argument("KalmanTracker::update: stamp " + std::to_string(stamp_s) + " does not advance");
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;
  last_stamp_ = stamp_s;
  started_ = true;
  for (Track& t : tracks_) predict(t, dt);

  // Associate: minimum total distance, pairs beyond the gate never.
  const std::size_t nt = tracks_.size(), nd = detections.size();
  std::vector<int> track_of_detection(nd, -1);
  std::vector<double> distance(nt * nd);
  for (std::size_t i = 0; i < nt; ++i)
    for (std::size_t j = 0; j < nd; ++j)
      distance[i * nd + j] = norm(detections[j].ground_m - Vec2{tracks_[i].x[0], tracks_[i].x[1]});
  const std::vector<int> assign = metrics::gatedAssignment(distance, nt, nd, params_.gate_m);
  for (std::size_t i = 0; i < nt; ++i)
    if (assign[i] >= 0) track_of_detection[static_cast<std::size_t>(assign[i])] = static_cast<int>(i);
  std::vector<bool> updated(nt, false);
  for (std::size_t j = 0; j < nd; ++j) {
    const int i = track_of_detection[j];
    if (i < 0) continue;
    Track& t = tracks_[static_cast<std::size_t>(i)];
    correct(t, detections[j].ground_m);
    ++t.hits;
    t.last_seen_s = stamp_s;
    updated[static_cast<std::size_t>(i)] = true;
  }
  std::vector<TrackEstimate> out;
  for (std::size_t i = 0; i < nt; ++i) {
    const Track& t = tracks_[i];
    if (!updated[i] || t.hits < params_.hits_to_confirm) continue;
    out.push_back({t.id, {t.x[0], t.x[1]}, {t.x[2], t.x[3]}, t.p[0], t.p[1], t.p[5], stamp_s - t.born_s});
  }
  // Births from unmatched detections; deaths of long-unseen tracks.
  const double pos_var = params_.measurement_noise_m * params_.measurement_noise_m;
  const double vel_var = params_.initial_speed_std_mps * params_.initial_speed_std_mps;
  for (std::size_t j = 0; j < nd; ++j) {
    if (track_of_detection[j] >= 0) continue;
    Track t{next_id_++, {detections[j].ground_m.x, detections[j].ground_m.y, 0.0, 0.0}, {}, 1, stamp_s, stamp_s};
    t.p[0] = t.p[5] = pos_var;
    t.p[10] = t.p[15] = vel_var;
    tracks_.push_back(t);
  }
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& t) { return stamp_s - t.last_seen_s > params_.max_unseen_s; }),
                tracks_.end());
  return out;
}

}  // namespace intent::tracking
