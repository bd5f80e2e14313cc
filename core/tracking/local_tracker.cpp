#include "tracking/local_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tracking/one_per_detection.h"
#include "tracking/seeded_clusters.h"

namespace intent::tracking {

LocalTracker::LocalTracker(const LocalTrackerParams& params)
    : params_(params), rng_(params.seed), book_(params.tracks) {
  if (params_.particles < 10 || !(params_.observation_std_m > 0) ||
      !(params_.proposal_fraction >= 0 && params_.proposal_fraction <= 1))
    throw std::invalid_argument(
        "LocalTrackerParams: need >= 10 particles, positive noise, "
        "proposal_fraction in [0, 1]");
}

void LocalTracker::predict(double dt) {
  std::normal_distribution<double> unit(0.0, 1.0);
  const double sv = params_.velocity_noise_mps2 * std::sqrt(dt);
  const double sp = params_.position_noise_mps * std::sqrt(dt);
  for (Particle& p : particles_) {
    p.velocity += Vec2{unit(rng_), unit(rng_)} * sv;
    p.position += p.velocity * dt + Vec2{unit(rng_), unit(rng_)} * sp;
  }
}

// Redraws `fraction` of the particles around the detections.
void LocalTracker::propose(std::span<const Detection> detections, double fraction) {
  if (detections.empty()) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto count = static_cast<std::size_t>(fraction * static_cast<double>(params_.particles));
  // The particles replaced are spread over the set (a stride), not a block, so no region of the
  // cloud is systematically emptied.
  const std::size_t stride = std::max<std::size_t>(1, particles_.size() / std::max<std::size_t>(1, count));
  for (std::size_t k = 0; k < count && k * stride < particles_.size(); ++k) {
    const Detection& d = detections[k % detections.size()];
    // A redrawn particle borrows the velocity of the track it lands nearest (if any is close).
    Vec2 velocity;
    double nearest = params_.tracks.gate_m;
    for (const BookTrack& t : book_.tracks())
      if (const double dist = norm(t.position - d.ground_m); dist < nearest) {
        nearest = dist;
        velocity = t.velocity;
      }
    particles_[k * stride] = {d.ground_m + Vec2{unit(rng_), unit(rng_)} * params_.observation_std_m,
                              velocity + Vec2{unit(rng_), unit(rng_)} * params_.velocity_noise_mps2 * 0.5, 1.0};
  }
}

void LocalTracker::weigh(std::span<const Detection> detections) {
  const double inv2s2 = 1.0 / (2.0 * params_.observation_std_m * params_.observation_std_m);
  for (Particle& p : particles_) {
    double w = params_.clutter_weight;
    for (const Detection& d : detections) w += std::exp(-normSq(p.position - d.ground_m) * inv2s2);
    p.weight = w;
  }
}

void LocalTracker::resample() {
  double total = 0.0;
  for (const Particle& p : particles_) total += p.weight;
  const std::size_t n = params_.particles;
  scratch_.resize(n);
  std::uniform_real_distribution<double> start(0.0, total / static_cast<double>(n));
  double target = start(rng_), cumulative = 0.0;
  std::size_t i = 0;
  for (std::size_t k = 0; k < n; ++k) {
    while (i + 1 < particles_.size() && cumulative + particles_[i].weight < target)
      cumulative += particles_[i++].weight;
    scratch_[k] = particles_[i];
    scratch_[k].weight = 1.0 / static_cast<double>(n);
    target += total / static_cast<double>(n);
  }
  particles_.swap(scratch_);
}

void LocalTracker::clusterize(std::span<const Detection> detections) {
  std::vector<WeightedPoint> points;
  points.reserve(particles_.size());
  for (const Particle& p : particles_) points.push_back({p.position, p.weight});
  std::vector<GaussianComponent> comps = params_.seed_with_detections
                                             ? clustersAtDetections(points, detections, params_.clusters)
                                             : kclusterize(points, params_.clusters);
  belief_.clear();
  std::vector<Vec2> velocities;
  velocities.reserve(particles_.size());
  for (const Particle& p : particles_) velocities.push_back(p.velocity);
  std::vector<Vec2> component_velocity = componentMeans(points, velocities, comps, params_.clusters.q_m);
  if (params_.one_component_per_detection)
    mergeComponentsOfOneDetection(comps, component_velocity, detections, params_.tracks.gate_m);
  const double min_weight =
      params_.min_component_share / static_cast<double>(std::max<std::size_t>(1, detections.size()));
  for (std::size_t c = 0; c < comps.size(); ++c) {
    if (comps[c].weight < min_weight) continue;
    belief_.push_back({comps[c], component_velocity[c]});
    // What the camera shares includes its own error at that place: the foot-point covariance
    // of the detection that supports the component (long along the viewing ray). The cloud
    // alone says how well the filter averaged this camera's view, not how wrong the view is.
    if (const int d = nearestDetection(comps[c].mean, detections, params_.tracks.gate_m); d >= 0) {
      const Detection& nearest = detections[static_cast<std::size_t>(d)];
      belief_.back().gaussian.covariance = belief_.back().gaussian.covariance + nearest.ground_covariance_m2;
      belief_.back().appearance = nearest.appearance;
    }
  }
}

std::vector<TrackEstimate> LocalTracker::update(double stamp_s, std::span<const Detection> detections) {
  if (!std::isfinite(stamp_s) || (started_ && !(stamp_s > last_stamp_)))
    throw std::invalid_argument("LocalTracker::update: stamp " + std::to_string(stamp_s) + " does not advance");
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;
  last_stamp_ = stamp_s;
  if (!started_) {
    // Until something is seen the particles sit on the first detections (or nowhere useful).
    particles_.assign(params_.particles, Particle{{}, {}, 1.0});
    started_ = true;
    propose(detections, 1.0);
  } else {
    predict(dt);
    propose(detections, params_.proposal_fraction);
  }
  weigh(detections);
  resample();
  clusterize(detections);
  std::vector<TrackObservation> observations;
  for (const BeliefComponent& c : belief_)
    observations.push_back({c.gaussian.mean, c.velocity_mps, c.gaussian.covariance.xx, c.gaussian.covariance.xy,
                            c.gaussian.covariance.yy});
  return book_.update(stamp_s, observations);
}

}  // namespace intent::tracking
