#include "sim/simulated_camera.h"

#include <cmath>
#include <stdexcept>

namespace intent::sim {

SimulatedCamera::SimulatedCamera(const SimulatedCameraParams& params) : params_(params), rng_(params.seed) {
  const auto& v = params_.field_of_view;
  if (!(v.max.x > v.min.x && v.max.y > v.min.y))
    throw std::invalid_argument("SimulatedCameraParams.field_of_view is empty");
  if (!(params_.height_m > params_.person_height_m))
    throw std::invalid_argument("SimulatedCameraParams.height_m must exceed person_height_m");
  if (!(params_.noise_std_m >= 0.0) || !(params_.miss_probability >= 0.0 && params_.miss_probability <= 1.0) ||
      !(params_.false_positives_per_frame >= 0.0))
    throw std::invalid_argument("SimulatedCameraParams noise figures out of range");
}

bool SimulatedCamera::sees(Vec2 p) const {
  const auto& v = params_.field_of_view;
  return p.x >= v.min.x && p.x <= v.max.x && p.y >= v.min.y && p.y <= v.max.y;
}

bool SimulatedCamera::occluded(std::span<const Vec2> people, std::size_t i) const {
  const Vec2 to_b = people[i] - params_.foot_m;
  const double d_b = norm(to_b);
  if (d_b <= 0.0) return false;
  const Vec2 dir = to_b / d_b;
  // Ground reach of a head at distance d from the foot: d * H / (H - h).
  const double stretch = params_.height_m / (params_.height_m - params_.person_height_m);
  for (std::size_t j = 0; j < people.size(); ++j) {
    if (j == i) continue;
    const Vec2 to_a = people[j] - params_.foot_m;
    const double along = dot(to_a, dir);
    if (along <= 0.0 || along >= d_b) continue;
    const double lateral = std::abs(det(dir, to_a));
    if (lateral <= params_.occlusion_width_m && along * stretch >= d_b) return true;
  }
  return false;
}

std::vector<tracking::Detection> SimulatedCamera::observe(std::span<const Vec2> people) {
  std::normal_distribution<double> noise(0.0, params_.noise_std_m);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<tracking::Detection> out;
  for (std::size_t i = 0; i < people.size(); ++i) {
    if (!sees(people[i])) continue;
    // Draw the miss even for occluded people so that the random stream, and so every later
    // frame, does not depend on who happens to be hidden.
    const bool missed = unit(rng_) < params_.miss_probability;
    const Vec2 jitter{noise(rng_), noise(rng_)};
    if (missed || occluded(people, i)) continue;
    tracking::Detection d;
    d.camera = params_.camera;
    d.ground_m = people[i] + jitter;
    d.score = 1.0;
    // What the camera knows of its own error: the noise it adds, plus its calibration's.
    const double var =
        params_.noise_std_m * params_.noise_std_m + params_.calibration_std_m * params_.calibration_std_m;
    d.ground_covariance_m2 = {var, 0.0, var};
    out.push_back(d);
  }
  std::poisson_distribution<int> clutter(params_.false_positives_per_frame);
  const int fp = params_.false_positives_per_frame > 0.0 ? clutter(rng_) : 0;
  const auto& v = params_.field_of_view;
  std::uniform_real_distribution<double> x(v.min.x, v.max.x), y(v.min.y, v.max.y);
  for (int k = 0; k < fp; ++k) {
    tracking::Detection d;
    d.camera = params_.camera;
    d.ground_m = {x(rng_), y(rng_)};
    d.score = 0.5;
    const double var =
        params_.noise_std_m * params_.noise_std_m + params_.calibration_std_m * params_.calibration_std_m;
    d.ground_covariance_m2 = {var, 0.0, var};  // a false detection looks like any other
    out.push_back(d);
  }
  return out;
}

}  // namespace intent::sim
