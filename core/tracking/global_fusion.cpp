#include "tracking/global_fusion.h"

#include <cmath>

namespace intent::tracking {

GlobalFusion::GlobalFusion(const GlobalFusionParams& params)
    : params_(params), rng_(params.seed), book_(params.tracks) {}

void GlobalFusion::receive(int camera, double stamp_s, std::span<const BeliefComponent> belief) {
  latest_[camera] = {stamp_s, std::vector<BeliefComponent>(belief.begin(), belief.end())};
}

std::vector<TrackEstimate> GlobalFusion::update(double stamp_s) {
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<WeightedPoint> points;
  std::vector<Vec2> velocities;
  last_cameras_.clear();
  for (const auto& [camera, received] : latest_) {
    if (stamp_s - received.stamp_s > params_.freshness_s || received.stamp_s > stamp_s) continue;
    last_cameras_.push_back(camera);
    for (const BeliefComponent& c : received.belief) {
      // Draw from N(mean, covariance) through its Cholesky factor.
      const auto& cov = c.gaussian.covariance;
      const double l11 = std::sqrt(cov.xx);
      const double l21 = l11 > 0 ? cov.xy / l11 : 0.0;
      const double l22 = std::sqrt(std::max(0.0, cov.yy - l21 * l21));
      for (std::size_t k = 0; k < params_.particles_per_component; ++k) {
        const double a = unit(rng_), b = unit(rng_);
        points.push_back({c.gaussian.mean + Vec2{l11 * a, l21 * a + l22 * b}, 1.0});
        velocities.push_back(c.velocity_mps);
      }
    }
  }
  const auto comps = kclusterize(points, params_.clusters);
  const std::vector<Vec2> velocity = componentMeans(points, velocities, comps, params_.clusters.q_m);
  std::vector<TrackObservation> observations;
  for (std::size_t c = 0; c < comps.size(); ++c)
    observations.push_back({comps[c].mean, velocity[c], comps[c].covariance.xx, comps[c].covariance.xy,
                            comps[c].covariance.yy});
  return book_.update(stamp_s, observations);
}

}  // namespace intent::tracking
