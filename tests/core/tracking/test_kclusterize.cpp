#include "tracking/kclusterize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace intent::tracking {
namespace {

std::vector<WeightedPoint> blob(std::mt19937_64& rng, Vec2 centre, double std_m, int n, double weight) {
  std::normal_distribution<double> d(0.0, std_m);
  std::vector<WeightedPoint> out;
  for (int i = 0; i < n; ++i) out.push_back({{centre.x + d(rng), centre.y + d(rng)}, weight});
  return out;
}

TEST(KClusterize, FindsOneComponentPerPersonWithTheirShareOfWeight) {
  std::mt19937_64 rng(1);
  std::vector<WeightedPoint> pts;
  for (const auto& [c, n] : std::vector<std::pair<Vec2, int>>{{{0, 0}, 200}, {{3, 0}, 150}, {{0, 4}, 100}}) {
    auto b = blob(rng, c, 0.08, n, 1.0 / 450.0);
    pts.insert(pts.end(), b.begin(), b.end());
  }
  const auto comps = kclusterize(pts);
  ASSERT_EQ(comps.size(), 3u);
  EXPECT_NEAR(comps[0].weight, 200.0 / 450.0, 1e-12);
  EXPECT_NEAR(comps[0].mean.x, 0.0, 0.03);
  EXPECT_NEAR(comps[1].mean.x, 3.0, 0.03);
  EXPECT_NEAR(comps[2].mean.y, 4.0, 0.03);
  EXPECT_NEAR(std::sqrt(comps[0].covariance.xx), 0.08, 0.02);
  EXPECT_EQ(kclusterize(pts)[1].mean, comps[1].mean);  // deterministic
}

TEST(KClusterize, DropsSmallGroupsOfStrayParticles) {
  std::mt19937_64 rng(2);
  auto pts = blob(rng, {0, 0}, 0.08, 100, 0.01);
  pts.push_back({{5, 5}, 0.01});
  pts.push_back({{5.1, 5}, 0.01});
  EXPECT_EQ(kclusterize(pts).size(), 1u);
}

TEST(KClusterize, SplitsAClusterWiderThanQAndMergesCloseOnes) {
  std::mt19937_64 rng(3);
  // Two people 0.7 m apart: seeds may cover both with one cluster; the split separates them.
  auto pts = blob(rng, {0, 0}, 0.05, 100, 1.0);
  auto other = blob(rng, {0.7, 0}, 0.05, 100, 1.0);
  pts.insert(pts.end(), other.begin(), other.end());
  const auto two = kclusterize(pts);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(std::abs(two[0].mean.x - two[1].mean.x), 0.7, 0.05);
  // One person's cloud whose extreme particles are more than q apart stays one component.
  // (Clouds wider than about q/4 in std fragment: q must match the filter's spread.)
  auto one = blob(rng, {0, 0}, 0.08, 400, 1.0);
  double widest = 0.0;
  for (const auto& a : one)
    for (const auto& b : one) widest = std::max(widest, norm(a.position - b.position));
  ASSERT_GT(widest, 0.45);
  const auto comps = kclusterize(one);
  ASSERT_EQ(comps.size(), 1u);
  EXPECT_LT(norm(comps[0].mean), 0.02);
}

TEST(KClusterize, EmptyInputGivesAnEmptyMixture) { EXPECT_TRUE(kclusterize({}).empty()); }

}  // namespace
}  // namespace intent::tracking
