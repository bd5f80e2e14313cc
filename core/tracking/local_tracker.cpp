#include "tracking/local_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/hungarian.h"

namespace intent::tracking {

LocalTracker::LocalTracker(const LocalTrackerParams& params) : params_(params), rng_(params.seed) {
  if (params_.particles < 10 || !(params_.observation_std_m > 0) || !(params_.gate_m > 0) ||
      !(params_.proposal_fraction >= 0 && params_.proposal_fraction <= 1) || params_.hits_to_confirm < 1)
    throw std::invalid_argument("LocalTrackerParams: need >= 10 particles, positive noise and gate, "
                                "proposal_fraction in [0, 1], hits_to_confirm >= 1");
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

void LocalTracker::propose(std::span<const Detection> detections) {
  if (detections.empty()) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto count = static_cast<std::size_t>(params_.proposal_fraction * static_cast<double>(params_.particles));
  // The particles replaced are spread over the set (a stride), not a block, so no region of the
  // cloud is systematically emptied.
  const std::size_t stride = std::max<std::size_t>(1, particles_.size() / std::max<std::size_t>(1, count));
  for (std::size_t k = 0; k < count && k * stride < particles_.size(); ++k) {
    const Detection& d = detections[k % detections.size()];
    // A redrawn particle borrows the velocity of the track it lands nearest (if any is close).
    Vec2 velocity;
    double nearest = params_.gate_m;
    for (const Track& t : tracks_)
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
    while (i + 1 < particles_.size() && cumulative + particles_[i].weight < target) cumulative += particles_[i++].weight;
    scratch_[k] = particles_[i];
    scratch_[k].weight = 1.0 / static_cast<double>(n);
    target += total / static_cast<double>(n);
  }
  particles_.swap(scratch_);
}

void LocalTracker::clusterize(std::size_t detections) {
  std::vector<WeightedPoint> points;
  points.reserve(particles_.size());
  for (const Particle& p : particles_) points.push_back({p.position, p.weight});
  const auto comps = kclusterize(points, params_.clusters);
  belief_.clear();
  std::vector<Vec2> velocity_sum(comps.size());
  std::vector<double> weight_sum(comps.size(), 0.0);
  for (const Particle& p : particles_) {
    std::size_t best = comps.size();
    double best_d = params_.clusters.q_m * params_.clusters.q_m;
    for (std::size_t c = 0; c < comps.size(); ++c)
      if (const double d = normSq(p.position - comps[c].mean); d <= best_d) {
        best_d = d;
        best = c;
      }
    if (best == comps.size()) continue;
    velocity_sum[best] += p.velocity * p.weight;
    weight_sum[best] += p.weight;
  }
  const double min_weight = params_.min_component_share / static_cast<double>(std::max<std::size_t>(1, detections));
  for (std::size_t c = 0; c < comps.size(); ++c) {
    if (comps[c].weight < min_weight) continue;
    belief_.push_back({comps[c], weight_sum[c] > 0 ? velocity_sum[c] / weight_sum[c] : Vec2{}});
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
    if (!detections.empty()) {
      const double keep = params_.proposal_fraction;
      params_.proposal_fraction = 1.0;
      propose(detections);
      params_.proposal_fraction = keep;
    }
  } else {
    predict(dt);
    propose(detections);
  }
  for (Track& t : tracks_) t.position += t.velocity * dt;
  weigh(detections);
  resample();
  clusterize(detections.size());

  // Associate components with tracks' predictions: confirmed tracks first, so that a
  // candidate born last frame next to a briefly missed person cannot take their identity.
  const std::size_t nc = belief_.size();
  std::vector<int> track_of(nc, -1);
  for (const bool confirmed : {true, false}) {
    std::vector<std::size_t> rows, cols;
    for (std::size_t i = 0; i < tracks_.size(); ++i)
      if ((tracks_[i].hits >= params_.hits_to_confirm) == confirmed) rows.push_back(i);
    for (std::size_t c = 0; c < nc; ++c)
      if (track_of[c] < 0) cols.push_back(c);
    if (rows.empty() || cols.empty()) continue;
    const double forbidden = 1e6 * params_.gate_m;
    std::vector<double> cost(rows.size() * cols.size());
    for (std::size_t a = 0; a < rows.size(); ++a)
      for (std::size_t b = 0; b < cols.size(); ++b) {
        const double d = norm(belief_[cols[b]].gaussian.mean - tracks_[rows[a]].position);
        cost[a * cols.size() + b] = d <= params_.gate_m ? d : forbidden;
      }
    const auto assign = metrics::minCostAssignment(cost, rows.size(), cols.size());
    for (std::size_t a = 0; a < rows.size(); ++a)
      if (assign[a] >= 0 && cost[a * cols.size() + static_cast<std::size_t>(assign[a])] < forbidden)
        track_of[cols[static_cast<std::size_t>(assign[a])]] = static_cast<int>(rows[a]);
  }
  std::vector<TrackEstimate> out;
  for (std::size_t c = 0; c < nc; ++c) {
    const BeliefComponent& comp = belief_[c];
    if (track_of[c] < 0) {
      // A component no track claims: a candidate person, reported once seen again.
      tracks_.push_back({next_id_++, comp.gaussian.mean, comp.velocity_mps, 1, stamp_s, stamp_s});
      continue;
    }
    Track& t = tracks_[static_cast<std::size_t>(track_of[c])];
    t.position = comp.gaussian.mean;
    t.velocity = comp.velocity_mps;
    ++t.hits;
    t.last_seen_s = stamp_s;
    if (t.hits >= params_.hits_to_confirm)
      out.push_back({t.id, t.position, t.velocity, comp.gaussian.covariance.xx, comp.gaussian.covariance.xy,
                     comp.gaussian.covariance.yy, stamp_s - t.born_s});
  }
  std::erase_if(tracks_, [&](const Track& t) { return stamp_s - t.last_seen_s > params_.max_coast_s; });
  return out;
}

}  // namespace intent::tracking
