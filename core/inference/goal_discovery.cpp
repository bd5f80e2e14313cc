#include "inference/goal_discovery.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intent::inference {

namespace {

struct Cluster {
  Vec2 sum;
  std::size_t count = 0;
  Vec2 centre() const { return sum / static_cast<double>(count); }
};

std::size_t nearestWithin(const std::vector<Vec2>& centres, Vec2 p, double radius) {
  std::size_t best = centres.size();
  double best_d2 = radius * radius;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    const double d2 = normSq(centres[c] - p);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = c;
    }
  }
  return best;
}

}  // namespace

std::vector<Goal> discoverGoals(std::span<const Vec2> endpoints, const GoalDiscoveryParams& params) {
  // Leader clustering seeds the centres (an endpoint farther than the radius from every centre
  // starts a new one), then a few rounds of "assign to nearest centre within radius, move the
  // centre to the mean" settle them, as in k-means without having to know k.
  std::vector<Vec2> centres;
  for (const Vec2& p : endpoints)
    if (nearestWithin(centres, p, params.cluster_radius_m) == centres.size()) centres.push_back(p);
  std::vector<Cluster> clusters;
  for (int it = 0; it < params.iterations; ++it) {
    clusters.assign(centres.size(), Cluster{});
    for (const Vec2& p : endpoints) {
      const std::size_t c = nearestWithin(centres, p, params.cluster_radius_m);
      if (c == centres.size()) continue;
      clusters[c].sum += p;
      ++clusters[c].count;
    }
    std::vector<Vec2> moved;
    for (const Cluster& c : clusters)
      if (c.count > 0) moved.push_back(c.centre());
    if (moved == centres) break;
    centres = std::move(moved);
  }

  const auto needed = std::max<std::size_t>(
      params.min_support,
      static_cast<std::size_t>(std::ceil(params.min_support_fraction * static_cast<double>(endpoints.size()))));
  struct Found {
    Vec2 centre;
    std::size_t support;
    double spread_sq;
  };
  std::vector<Found> found;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    double spread = 0.0;
    std::size_t support = 0;
    for (const Vec2& p : endpoints) {
      if (nearestWithin(centres, p, params.cluster_radius_m) != c) continue;
      spread += normSq(p - centres[c]);
      ++support;
    }
    if (support >= needed) found.push_back({centres[c], support, spread / static_cast<double>(support)});
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    if (a.support != b.support) return a.support > b.support;
    if (a.centre.x != b.centre.x) return a.centre.x < b.centre.x;
    return a.centre.y < b.centre.y;
  });
  std::vector<Goal> goals;
  for (const Found& f : found) {
    Goal g;
    g.id = static_cast<int>(goals.size());
    g.name = "discovered " + std::to_string(g.id);
    g.position = f.centre;
    g.radius_m = std::max(params.min_goal_radius_m, 2.0 * std::sqrt(f.spread_sq));
    goals.push_back(std::move(g));
  }
  return goals;
}

}  // namespace intent::inference
