#pragma once
// A person's motion parameters, fitted online from their own track: how fast they like to walk,
// how fast and how sharply they can, and how noisy their velocity is around what a model
// predicts. Robust statistics over a sliding window, shrunk toward defaults while the track is
// short, so the first second of a track neither zero-pads nor trusts two samples.

#include <cstddef>
#include <deque>

#include "geometry/covariance2.h"
#include "geometry/vec2.h"

namespace intent::inference {

struct MotionFitParams {
  std::size_t window_samples = 25;    // most recent velocity samples used
  double prior_weight_samples = 5.0;  // the defaults count as this many samples
  double default_preferred_speed_mps = 1.3;
  double default_max_speed_mps = 2.0;
  double default_max_acceleration_mps2 = 4.0;  // a sharp walking turn: 90 deg at 1.3 m/s in 0.5 s
  double default_velocity_sigma_mps = 0.3;     // per axis
  double velocity_sigma_floor_mps = 0.1;       // no axis of the covariance below this
};

using intent::Covariance2;  // velocity noise, (m/s)^2

struct FittedMotion {
  double preferred_speed_mps;
  double max_speed_mps;
  double max_acceleration_mps2;
  Covariance2 velocity_noise;
};

class MotionFit {
 public:
  explicit MotionFit(const MotionFitParams& params = {});

  // One observed velocity. Stamps must increase (throws std::invalid_argument otherwise).
  void add(double stamp_s, Vec2 velocity);

  FittedMotion estimate() const;
  std::size_t samples() const { return samples_.size(); }

 private:
  struct Sample {
    double stamp_s;
    Vec2 velocity;
  };
  MotionFitParams params_;
  std::deque<Sample> samples_;
};

// The covariance with every eigenvalue raised to at least floor^2.
Covariance2 flooredCovariance(const Covariance2& c, double floor_sigma);

}  // namespace intent::inference
