#include "tracking/seeded_clusters.h"

#include <cmath>

namespace intent::tracking {

std::vector<GaussianComponent> clustersAtDetections(std::span<const WeightedPoint> points,
                                                    std::span<const Detection> detections,
                                                    const KClusterizeParams& params) {
  if (detections.empty()) return kclusterize(points, params);
  const double merge2 = std::pow(params.merge_fraction * params.q_m, 2);
  std::vector<std::size_t> seed_of(detections.size());
  for (std::size_t d = 0; d < detections.size(); ++d) {
    seed_of[d] = d;
    for (std::size_t e = 0; e < d; ++e)
      if (seed_of[e] == e && normSq(detections[d].ground_m - detections[e].ground_m) < merge2) {
        seed_of[d] = e;
        break;
      }
  }
  std::vector<std::vector<std::size_t>> members(detections.size());
  std::vector<WeightedPoint> rest;
  const double q2 = params.q_m * params.q_m;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t best = detections.size();
    double best_d = q2;
    for (std::size_t d = 0; d < detections.size(); ++d)
      if (const double dist = normSq(points[i].position - detections[d].ground_m); dist < best_d)
        best_d = dist, best = d;
    if (best < detections.size()) members[seed_of[best]].push_back(i);
    else rest.push_back(points[i]);
  }
  std::vector<GaussianComponent> comps;
  for (const auto& m : members)
    if (m.size() >= params.min_particles) comps.push_back(summarise(points, m, params.covariance_floor_m));
  for (const GaussianComponent& c : kclusterize(rest, params)) {
    bool near_detection = false;
    for (const Detection& d : detections) near_detection |= normSq(c.mean - d.ground_m) < q2;
    if (!near_detection) comps.push_back(c);
  }
  return comps;
}

}  // namespace intent::tracking
