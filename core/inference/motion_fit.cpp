#include "inference/motion_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace intent::inference {

namespace {

// The q-quantile (0..1) of values, by nearest rank; values is reordered.
double quantile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

double shrink(double estimate, double n, double prior, double prior_n) {
  return (n * estimate + prior_n * prior) / (n + prior_n);
}

}  // namespace

Covariance2 flooredCovariance(const Covariance2& c, double floor_sigma) {
  const double floor_var = floor_sigma * floor_sigma;
  const double half_trace = 0.5 * (c.xx + c.yy);
  const double radius = std::sqrt(0.25 * (c.xx - c.yy) * (c.xx - c.yy) + c.xy * c.xy);
  const double l1 = half_trace + radius, l2 = half_trace - radius;
  if (l2 >= floor_var) return c;
  // Eigenvector of l1; the other is its perpendicular.
  Vec2 e1 = std::abs(c.xy) > 0.0 ? normalized(Vec2{l1 - c.yy, c.xy}) : (c.xx >= c.yy ? Vec2{1.0, 0.0} : Vec2{0.0, 1.0});
  const Vec2 e2 = perpLeft(e1);
  const double a = std::max(l1, floor_var), b = std::max(l2, floor_var);
  return {a * e1.x * e1.x + b * e2.x * e2.x, a * e1.x * e1.y + b * e2.x * e2.y, a * e1.y * e1.y + b * e2.y * e2.y};
}

MotionFit::MotionFit(const MotionFitParams& params) : params_(params) {
  if (params_.window_samples < 2) throw std::invalid_argument("MotionFitParams.window_samples must be >= 2");
}

void MotionFit::add(double stamp_s, Vec2 velocity) {
  if (!samples_.empty() && !(stamp_s > samples_.back().stamp_s))
    throw std::invalid_argument("MotionFit: stamp " + std::to_string(stamp_s) + " does not follow " +
                                std::to_string(samples_.back().stamp_s));
  samples_.push_back({stamp_s, velocity});
  if (samples_.size() > params_.window_samples) samples_.pop_front();
}

FittedMotion MotionFit::estimate() const {
  const MotionFitParams& p = params_;
  const double n0 = p.prior_weight_samples;
  const double sigma0_sq = p.default_velocity_sigma_mps * p.default_velocity_sigma_mps;
  FittedMotion fit{p.default_preferred_speed_mps,
                   p.default_max_speed_mps,
                   p.default_max_acceleration_mps2,
                   {sigma0_sq, 0.0, sigma0_sq}};

  std::vector<double> speeds;
  for (const Sample& s : samples_) speeds.push_back(norm(s.velocity));
  if (!speeds.empty()) {
    const double n = static_cast<double>(speeds.size());
    fit.preferred_speed_mps = shrink(quantile(speeds, 0.5), n, p.default_preferred_speed_mps, n0);
    fit.max_speed_mps =
        std::max(1.25 * fit.preferred_speed_mps, shrink(quantile(speeds, 0.95), n, p.default_max_speed_mps, n0));
  }

  // Step-to-step velocity changes: how sharply the person turns and how unpredictable they are.
  std::vector<Vec2> changes;
  std::vector<double> accelerations, change_norms;
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    const Vec2 dv = samples_[i].velocity - samples_[i - 1].velocity;
    changes.push_back(dv);
    change_norms.push_back(norm(dv));
    accelerations.push_back(norm(dv) / (samples_[i].stamp_s - samples_[i - 1].stamp_s));
  }
  if (!changes.empty()) {
    const double m = static_cast<double>(changes.size());
    // A capability, not a habit: someone walking steadily has not shown how sharply they can
    // turn, so observations only ever raise the default limit.
    fit.max_acceleration_mps2 = std::max(p.default_max_acceleration_mps2,
                                         shrink(quantile(accelerations, 0.9), m, p.default_max_acceleration_mps2, n0));
    // Robust: changes beyond 3x the median change (tracker jumps) do not count. Half the
    // second moment of the change is the per-sample noise when samples are independent.
    std::vector<double> sorted_norms = change_norms;
    const double cutoff = 3.0 * quantile(sorted_norms, 0.5);
    Covariance2 sum;
    double used = 0.0;
    for (std::size_t i = 0; i < changes.size(); ++i) {
      if (cutoff > 0.0 && change_norms[i] > cutoff) continue;
      sum.xx += 0.5 * changes[i].x * changes[i].x;
      sum.xy += 0.5 * changes[i].x * changes[i].y;
      sum.yy += 0.5 * changes[i].y * changes[i].y;
      used += 1.0;
    }
    fit.velocity_noise = {(sum.xx + n0 * sigma0_sq) / (used + n0), sum.xy / (used + n0),
                          (sum.yy + n0 * sigma0_sq) / (used + n0)};
  }
  fit.velocity_noise = flooredCovariance(fit.velocity_noise, p.velocity_sigma_floor_mps);
  return fit;
}

}  // namespace intent::inference
