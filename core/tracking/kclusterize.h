#pragma once
// KClusterize (PTracking, Previtali & Iocchi): weighted particles to a Gaussian mixture without
// being told how many clusters there are.
//   1. Seeds, heaviest particle first: a particle farther than q from every seed is a new seed.
//   2. Every particle joins its nearest seed; seeds move to their members' means for a few
//      rounds (k-means style), so seeds planted in a cloud's tail are pulled back into it, and
//      a seed that comes within q/2 of a heavier one is dropped (the two were one cloud).
//   3. A cluster with fewer than min_particles members is noise and is dropped.
//   4. A cluster whose two farthest particles are more than q apart is split in two around
//      them, if the two halves are more than q apart themselves (two people, not one cloud).
//   5. Clusters whose means are closer than merge_fraction * q are merged.
//   6. Each cluster becomes (weight, mean, covariance).

#include <cstddef>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "inference/motion_fit.h"

namespace intent::tracking {

struct WeightedPoint {
  Vec2 position;  // m
  double weight;  // >= 0
};

struct GaussianComponent {
  double weight;                      // sum of the members' weights
  Vec2 mean;                          // m
  inference::Covariance2 covariance;  // m^2, floored
};

struct KClusterizeParams {
  double q_m = 0.45;                 // cluster scale on the ground: about a person's width
  double merge_fraction = 0.3;       // means closer than this times q merge
  std::size_t min_particles = 5;     // smaller clusters are noise
  int refinement_rounds = 5;         // seed-to-mean moves after the greedy seeding
  double covariance_floor_m = 0.05;  // no axis narrower than this (std)
};

// Deterministic: the same points in the same order give the same mixture, heaviest first.
std::vector<GaussianComponent> kclusterize(std::span<const WeightedPoint> points, const KClusterizeParams& params = {});

// (weight, mean, covariance floored at floor_m std) of the points listed in `members`.
GaussianComponent summarise(std::span<const WeightedPoint> points, std::span<const std::size_t> members,
                            double floor_m);

// Each component's weighted mean of a per-point quantity (e.g. particle velocities): every
// point counts toward the nearest component mean within q; a component nobody reaches gets 0.
std::vector<Vec2> componentMeans(std::span<const WeightedPoint> points, std::span<const Vec2> values,
                                 std::span<const GaussianComponent> components, double q_m);

}  // namespace intent::tracking
