// GlobalFusion's gate: which (track, component) pairs of one camera's belief may match, and at
// what cost. Only pairs near the camera's components are looked at; the costs are those of the
// full matrix, bit for bit.

#include <algorithm>
#include <cmath>

#include "tracking/global_fusion.h"

namespace intent::tracking {

void GlobalFusion::gatedPairs(std::span<const BeliefComponent> components, std::span<const Vec2> track_position,
                              std::span<const double> track_trace, double gate,
                              std::vector<metrics::GatedPair>& out) const {
  out.clear();
  const std::size_t nt = tracks_.size(), nc = components.size();
  if (nt == 0 || nc == 0) return;
  // Position decides what may match (the gate); position and appearance together decide what
  // does. A pair without two histograms gets the appearance term of a typical match (1), so that
  // it neither wins nor loses by the missing colours.
  const double inv_app = 1.0 / params_.appearance_std;
  // d2 >= |d|^2 / trace(P + R) (the largest eigenvalue is at most the trace): a pair twice
  // beyond that bound is outside the gate without inverting anything.
  const double far_sq = 2.0 * params_.gate_sigma * params_.gate_sigma;
  // The same bound for a track against the box around all the components: a track farther from
  // the box than the bound with the widest component is outside every one's gate. (All tracks
  // are looked at when a component is not finite.)
  std::vector<double> component_trace(nc);
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  double min_trace = INFINITY, max_trace = -INFINITY;
  bool finite = true;
  for (std::size_t j = 0; j < nc; ++j) {
    const GaussianComponent& g = components[j].gaussian;
    component_trace[j] = g.covariance.xx + g.covariance.yy;
    finite = finite && std::isfinite(g.mean.x) && std::isfinite(g.mean.y) && std::isfinite(component_trace[j]);
    min_x = std::min(min_x, g.mean.x), max_x = std::max(max_x, g.mean.x);
    min_y = std::min(min_y, g.mean.y), max_y = std::max(max_y, g.mean.y);
    min_trace = std::min(min_trace, component_trace[j]), max_trace = std::max(max_trace, component_trace[j]);
  }
  const auto outside_box = [&](std::size_t i) {
    if (!finite) return false;
    const Vec2 p = track_position[i];
    const Vec2 off{std::max({0.0, min_x - p.x, p.x - max_x}), std::max({0.0, min_y - p.y, p.y - max_y})};
    // A margin far above rounding: a track kept out is beyond the bound for every component.
    return track_trace[i] + min_trace > 0.0 && normSq(off) > far_sq * (track_trace[i] + max_trace) * (1.0 + 1e-9);
  };
  for (std::size_t i = 0; i < nt; ++i) {
    if (outside_box(i)) continue;
    for (std::size_t j = 0; j < nc; ++j) {
      const double trace = track_trace[i] + component_trace[j];
      if (trace > 0.0 && normSq(components[j].gaussian.mean - track_position[i]) > far_sq * trace) continue;
      const double d2 = tracks_[i].filter.mahalanobisSq(components[j].gaussian.mean, components[j].gaussian.covariance);
      // The gate on the distance itself (not d2 against gate_sigma²), as it always was: bit for bit.
      if (!(std::sqrt(d2) <= params_.gate_sigma)) continue;
      const bool both = !tracks_[i].appearance.empty() && !components[j].appearance.empty();
      const double a = both ? bhattacharyyaDistance(tracks_[i].appearance, components[j].appearance) * inv_app : 1.0;
      const double cost = std::sqrt(d2 + a * a);
      if (cost <= gate) out.push_back({i, j, cost});
    }
  }
}

}  // namespace intent::tracking
