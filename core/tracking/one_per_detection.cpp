#include "tracking/one_per_detection.h"

#include <stdexcept>

namespace intent::tracking {

int nearestDetection(Vec2 where, std::span<const Detection> detections, double gate_m) {
  int nearest = -1;
  double nearest_m = gate_m;
  for (std::size_t d = 0; d < detections.size(); ++d)
    if (const double dist = norm(detections[d].ground_m - where); dist < nearest_m) {
      nearest_m = dist;
      nearest = static_cast<int>(d);
    }
  return nearest;
}

namespace {

// into := the moment-matched union of into and from (velocities likewise, weighted).
void absorb(GaussianComponent& into, Vec2& into_velocity, const GaussianComponent& from, Vec2 from_velocity) {
  const double w = into.weight + from.weight;
  if (!(w > 0.0)) return;
  const double a = into.weight / w, b = from.weight / w;
  const Vec2 mean = into.mean * a + from.mean * b;
  const Vec2 da = into.mean - mean, db = from.mean - mean;
  into.covariance = {a * (into.covariance.xx + da.x * da.x) + b * (from.covariance.xx + db.x * db.x),
                     a * (into.covariance.xy + da.x * da.y) + b * (from.covariance.xy + db.x * db.y),
                     a * (into.covariance.yy + da.y * da.y) + b * (from.covariance.yy + db.y * db.y)};
  into.mean = mean;
  into.weight = w;
  into_velocity = into_velocity * a + from_velocity * b;
}

}  // namespace

void mergeComponentsOfOneDetection(std::vector<GaussianComponent>& components, std::vector<Vec2>& velocities,
                                   std::span<const Detection> detections, double gate_m) {
  if (components.size() != velocities.size())
    throw std::invalid_argument("mergeComponentsOfOneDetection: one velocity per component");
  // Which detection each component is nearest to is decided before any merging, so that a
  // merged mean moving does not change the grouping.
  std::vector<int> detection_of(components.size());
  for (std::size_t c = 0; c < components.size(); ++c)
    detection_of[c] = nearestDetection(components[c].mean, detections, gate_m);
  std::vector<int> owner(detections.size(), -1);  // per detection, the component that keeps it
  std::vector<bool> absorbed(components.size(), false);
  for (std::size_t c = 0; c < components.size(); ++c) {
    const int d = detection_of[c];
    if (d < 0) continue;
    int& keeper = owner[static_cast<std::size_t>(d)];
    if (keeper < 0) {
      keeper = static_cast<int>(c);
      continue;
    }
    const auto k = static_cast<std::size_t>(keeper);
    absorb(components[k], velocities[k], components[c], velocities[c]);
    absorbed[c] = true;
  }
  std::size_t out = 0;
  for (std::size_t c = 0; c < components.size(); ++c) {
    if (absorbed[c]) continue;
    components[out] = components[c];
    velocities[out] = velocities[c];
    ++out;
  }
  components.resize(out);
  velocities.resize(out);
}

}  // namespace intent::tracking
