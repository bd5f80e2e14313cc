#include "tracking/kclusterize.h"

#include <algorithm>
#include <numeric>

namespace intent::tracking {

GaussianComponent summarise(std::span<const WeightedPoint> points, std::span<const std::size_t> members,
                            double floor_m) {
  double w = 0.0;
  Vec2 sum;
  for (std::size_t i : members) {
    w += points[i].weight;
    sum += points[i].position * points[i].weight;
  }
  // Zero-weight clusters get an unweighted mean so they still have a position.
  const bool weighted = w > 0.0;
  Vec2 mean;
  if (weighted) {
    mean = sum / w;
  } else {
    for (std::size_t i : members) mean += points[i].position;
    mean = mean / static_cast<double>(members.size());
  }
  inference::Covariance2 c;
  double norm_w = 0.0;
  for (std::size_t i : members) {
    const double wi = weighted ? points[i].weight : 1.0;
    const Vec2 d = points[i].position - mean;
    c.xx += wi * d.x * d.x;
    c.xy += wi * d.x * d.y;
    c.yy += wi * d.y * d.y;
    norm_w += wi;
  }
  c = {c.xx / norm_w, c.xy / norm_w, c.yy / norm_w};
  return {w, mean, inference::flooredCovariance(c, floor_m)};
}

namespace {

using Members = std::vector<std::size_t>;

// Splits a cluster around its two farthest members when they are more than q apart.
void splitWide(std::span<const WeightedPoint> points, std::vector<Members>& clusters, double q) {
  std::vector<Members> out;
  for (Members& m : clusters) {
    std::size_t a = 0, b = 0;
    double widest = -1.0;
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = i + 1; j < m.size(); ++j) {
        const double d = normSq(points[m[i]].position - points[m[j]].position);
        if (d > widest) {
          widest = d;
          a = m[i];
          b = m[j];
        }
      }
    if (widest <= q * q) {
      out.push_back(std::move(m));
      continue;
    }
    Members left, right;
    for (std::size_t i : m)
      (normSq(points[i].position - points[a].position) <= normSq(points[i].position - points[b].position) ? left
                                                                                                          : right)
          .push_back(i);
    // A single person's cloud has far-apart tail particles too: keep the split only if the two
    // halves are themselves more than q apart, i.e. look like two people.
    const auto centroid = [&](const Members& half) {
      Vec2 c;
      for (std::size_t i : half) c += points[i].position;
      return c / static_cast<double>(half.size());
    };
    if (left.empty() || right.empty() || norm(centroid(left) - centroid(right)) <= q) {
      out.push_back(std::move(m));
      continue;
    }
    out.push_back(std::move(left));
    out.push_back(std::move(right));
  }
  clusters = std::move(out);
}

}  // namespace

std::vector<GaussianComponent> kclusterize(std::span<const WeightedPoint> points, const KClusterizeParams& params) {
  const double q = params.q_m;
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return points[x].weight > points[y].weight; });
  // 1. Seeds.
  std::vector<Vec2> seeds;
  for (std::size_t i : order) {
    bool near = false;
    for (const Vec2& s : seeds)
      if (normSq(points[i].position - s) <= q * q) {
        near = true;
        break;
      }
    if (!near) seeds.push_back(points[i].position);
  }
  // 2. Nearest seed, then a few rounds of moving each seed to its members' mean (k-means
  // style), which pulls seeds planted in a cloud's tail back into it; emptied or tiny clusters
  // (3.) are dropped as noise each round.
  std::vector<Members> clusters;
  for (int round = 0; round < params.refinement_rounds + 1; ++round) {
    clusters.assign(seeds.size(), {});
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::size_t best = 0;
      for (std::size_t s = 1; s < seeds.size(); ++s)
        if (normSq(points[i].position - seeds[s]) < normSq(points[i].position - seeds[best])) best = s;
      if (!seeds.empty()) clusters[best].push_back(i);
    }
    std::erase_if(clusters, [&](const Members& m) { return m.size() < params.min_particles; });
    std::vector<Vec2> moved;
    for (const Members& m : clusters) {
      Vec2 c;
      for (std::size_t i : m) c += points[i].position;
      const Vec2 mean = c / static_cast<double>(m.size());
      // Seeds pulled into the same cloud would split it: one drawn within q/2 of a seed kept
      // before it (clusters come in seed order, heaviest seed first) is dropped.
      bool duplicate = false;
      for (const Vec2& kept : moved)
        if (normSq(kept - mean) < 0.25 * q * q) duplicate = true;
      if (!duplicate) moved.push_back(mean);
    }
    if (moved == seeds) break;
    seeds = std::move(moved);
  }
  // 4. Split.
  splitWide(points, clusters, q);
  std::erase_if(clusters, [&](const Members& m) { return m.size() < params.min_particles; });
  // 5. Merge near means (repeat until stable; each merge only reduces the count).
  std::vector<GaussianComponent> comps;
  for (bool merged = true; merged;) {
    merged = false;
    comps.clear();
    for (const Members& m : clusters) comps.push_back(summarise(points, m, params.covariance_floor_m));
    for (std::size_t i = 0; i < clusters.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < clusters.size() && !merged; ++j)
        if (norm(comps[i].mean - comps[j].mean) < params.merge_fraction * q) {
          clusters[i].insert(clusters[i].end(), clusters[j].begin(), clusters[j].end());
          clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  // 6. Heaviest first, ties by position, so the order is a function of the input alone.
  std::stable_sort(comps.begin(), comps.end(), [](const GaussianComponent& a, const GaussianComponent& b) {
    if (a.weight != b.weight) return a.weight > b.weight;
    return a.mean.x < b.mean.x || (a.mean.x == b.mean.x && a.mean.y < b.mean.y);
  });
  return comps;
}

std::vector<Vec2> componentMeans(std::span<const WeightedPoint> points, std::span<const Vec2> values,
                                 std::span<const GaussianComponent> components, double q_m) {
  std::vector<Vec2> sum(components.size());
  std::vector<double> weight(components.size(), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t best = components.size();
    double best_d = q_m * q_m;
    for (std::size_t c = 0; c < components.size(); ++c)
      if (const double d = normSq(points[i].position - components[c].mean); d <= best_d) {
        best_d = d;
        best = c;
      }
    if (best == components.size()) continue;
    sum[best] += values[i] * points[i].weight;
    weight[best] += points[i].weight;
  }
  for (std::size_t c = 0; c < components.size(); ++c) sum[c] = weight[c] > 0.0 ? sum[c] / weight[c] : Vec2{};
  return sum;
}

}  // namespace intent::tracking
