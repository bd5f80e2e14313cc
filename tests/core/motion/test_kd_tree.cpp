#include "motion/kd_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace intent::motion {
namespace {

std::vector<NeighbourHit> bruteForce(const std::vector<Vec2>& points, Vec2 q, std::size_t exclude, double radius,
                                     std::size_t k) {
  std::vector<NeighbourHit> all;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == exclude) continue;
    const double d2 = normSq(points[i] - q);
    if (d2 < radius * radius) all.push_back({i, d2});
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return a.distance_sq < b.distance_sq || (a.distance_sq == b.distance_sq && a.index < b.index);
  });
  if (all.size() > k) all.resize(k);
  return all;
}

TEST(KdTree, MatchesBruteForceOnRandomPoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  for (std::size_t n : {0u, 1u, 5u, 9u, 100u, 2000u}) {
    std::vector<Vec2> points(n);
    for (Vec2& p : points) p = {coord(rng), coord(rng)};
    const KdTree tree(points);
    std::vector<NeighbourHit> hits;
    for (int q = 0; q < 200; ++q) {
      const Vec2 query{coord(rng), coord(rng)};
      const std::size_t exclude = n == 0 ? 0 : static_cast<std::size_t>(q) % n;
      for (double radius : {1.0, 10.0, 1e9}) {
        for (std::size_t k : {1u, 3u, 10u, 50u}) {
          tree.nearest(query, exclude, radius, k, hits);
          const auto expected = bruteForce(points, query, exclude, radius, k);
          ASSERT_EQ(hits.size(), expected.size()) << "n=" << n << " r=" << radius << " k=" << k;
          for (std::size_t i = 0; i < hits.size(); ++i) {
            EXPECT_EQ(hits[i].index, expected[i].index);
            EXPECT_EQ(hits[i].distance_sq, expected[i].distance_sq);
          }
        }
      }
    }
  }
}

TEST(KdTree, BreaksDistanceTiesBySmallerIndex) {
  // Points on a lattice: many exactly equal distances.
  std::vector<Vec2> points;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y) points.push_back({double(x), double(y)});
  const KdTree tree(points);
  std::vector<NeighbourHit> hits;
  for (std::size_t k = 1; k < 30; ++k) {
    tree.nearest({0.0, 0.0}, points.size(), 100.0, k, hits);
    const auto expected = bruteForce(points, {0.0, 0.0}, points.size(), 100.0, k);
    ASSERT_EQ(hits.size(), expected.size());
    for (std::size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].index, expected[i].index) << k;
  }
}

TEST(KdTree, RadiusIsStrict) {
  const std::vector<Vec2> points{{0, 0}, {1, 0}, {2, 0}};
  const KdTree tree(points);
  std::vector<NeighbourHit> hits;
  tree.nearest({0, 0}, 0, 1.0, 10, hits);
  EXPECT_TRUE(hits.empty());
  tree.nearest({0, 0}, 0, 1.0000001, 10, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].index, 1u);
}

}  // namespace
}  // namespace intent::motion
