// clustersAtDetections: a camera's particles clustered around this step's detections, the rest
// left to KClusterize.

#include "tracking/seeded_clusters.h"

#include <gtest/gtest.h>

#include <vector>

namespace intent::tracking {
namespace {

// A 5 x 5 grid of particles 2 cm apart around `centre` (spread +-4 cm), each of `weight`.
void addCloud(std::vector<WeightedPoint>& points, Vec2 centre, double weight = 1.0) {
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) points.push_back({centre + Vec2{0.02 * i, 0.02 * j}, weight});
}

Detection at(Vec2 where) {
  Detection d;
  d.ground_m = where;
  return d;
}

void expectSameComponents(const std::vector<GaussianComponent>& a, const std::vector<GaussianComponent>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].weight, b[i].weight) << i;
    EXPECT_EQ(a[i].mean, b[i].mean) << i;
    EXPECT_EQ(a[i].covariance.xx, b[i].covariance.xx) << i;
    EXPECT_EQ(a[i].covariance.xy, b[i].covariance.xy) << i;
    EXPECT_EQ(a[i].covariance.yy, b[i].covariance.yy) << i;
  }
}

TEST(SeededClusters, WithoutDetectionsItIsKClusterize) {
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0}, 1.0);
  addCloud(points, {2.0, 1.0}, 0.5);
  const KClusterizeParams params;
  const auto seeded = clustersAtDetections(points, {}, params);
  EXPECT_EQ(seeded.size(), 2u);
  expectSameComponents(seeded, kclusterize(points, params));
}

TEST(SeededClusters, TwoPeopleCloserThanQAreTwoClusters) {
  const KClusterizeParams params;  // q = 0.45 m, merge below 0.135 m
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0}, 1.0);
  addCloud(points, {0.3, 0.0}, 2.0);
  // KClusterize alone sees one cloud: that is why the detections seed the clusters.
  ASSERT_EQ(kclusterize(points, params).size(), 1u);
  const std::vector<Detection> detections{at({0.0, 0.0}), at({0.3, 0.0})};
  const auto comps = clustersAtDetections(points, detections, params);
  ASSERT_EQ(comps.size(), 2u);
  // In detection order, each with exactly its own cloud.
  EXPECT_DOUBLE_EQ(comps[0].weight, 25.0);
  EXPECT_DOUBLE_EQ(comps[1].weight, 50.0);
  EXPECT_NEAR(comps[0].mean.x, 0.0, 1e-12);
  EXPECT_NEAR(comps[1].mean.x, 0.3, 1e-12);
  EXPECT_NEAR(comps[0].mean.y, 0.0, 1e-12);
  for (const GaussianComponent& c : comps) {
    // The grid's spread (std 0.028 m) is below the floor of 0.05 m.
    EXPECT_NEAR(c.covariance.xx, 0.05 * 0.05, 1e-12);
    EXPECT_NEAR(c.covariance.yy, 0.05 * 0.05, 1e-12);
  }
}

TEST(SeededClusters, EachParticleJoinsItsNearestDetectionWithinQ) {
  const KClusterizeParams params;
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  addCloud(points, {1.0, 0.0});
  points.push_back({{0.4, 0.0}, 5.0});  // 0.40 from the first, 0.60 from the second: the first's
  points.push_back({{0.5, 0.3}, 3.0});  // 0.58 from both, beyond q: neither's
  const std::vector<Detection> detections{at({0.0, 0.0}), at({1.0, 0.0})};
  const auto comps = clustersAtDetections(points, detections, params);
  ASSERT_EQ(comps.size(), 2u);  // the lone particle is too few for a cluster of its own
  EXPECT_DOUBLE_EQ(comps[0].weight, 30.0);
  EXPECT_NEAR(comps[0].mean.x, 5.0 * 0.4 / 30.0, 1e-12);
  EXPECT_DOUBLE_EQ(comps[1].weight, 25.0);
  EXPECT_NEAR(comps[1].mean.x, 1.0, 1e-12);
}

TEST(SeededClusters, ParticlesFarFromEveryDetectionAreLeftToKClusterize) {
  const KClusterizeParams params;
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  std::vector<WeightedPoint> coasting;  // a person the detector missed this frame
  addCloud(coasting, {3.0, -1.0}, 0.2);
  addCloud(coasting, {6.0, 2.0}, 0.1);
  points.insert(points.end(), coasting.begin(), coasting.end());
  const std::vector<Detection> detections{at({0.05, 0.0})};
  const auto comps = clustersAtDetections(points, detections, params);
  ASSERT_EQ(comps.size(), 3u);
  EXPECT_DOUBLE_EQ(comps[0].weight, 25.0);
  EXPECT_NEAR(comps[0].mean.x, 0.0, 1e-12);  // the particles' mean, not the detection
  // After the detections' clusters: what KClusterize makes of the rest, unchanged.
  const auto rest = kclusterize(coasting, params);
  ASSERT_EQ(rest.size(), 2u);
  expectSameComponents({comps.begin() + 1, comps.end()}, rest);
}

TEST(SeededClusters, DetectionsCloserThanTheMergeDistanceAreOnePersonBoxedTwice) {
  const KClusterizeParams params;  // merge below 0.3 * 0.45 = 0.135 m
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  addCloud(points, {0.1, 0.0});
  const auto twice = clustersAtDetections(points, std::vector<Detection>{at({0.0, 0.0}), at({0.1, 0.0})}, params);
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_DOUBLE_EQ(twice[0].weight, 50.0);
  EXPECT_NEAR(twice[0].mean.x, 0.05, 1e-12);
  // The same particles with the boxes 0.2 m apart: the detector says two people.
  const auto two = clustersAtDetections(points, std::vector<Detection>{at({-0.05, 0.0}), at({0.15, 0.0})}, params);
  EXPECT_EQ(two.size(), 2u);
}

TEST(SeededClusters, MergingFollowsTheFirstDetectionNotAChain) {
  const KClusterizeParams params;
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  addCloud(points, {0.1, 0.0});
  addCloud(points, {0.2, 0.0});
  // The second box is within the merge distance of the first, the third only of the second:
  // the third is a person of its own.
  const std::vector<Detection> detections{at({0.0, 0.0}), at({0.1, 0.0}), at({0.2, 0.0})};
  const auto comps = clustersAtDetections(points, detections, params);
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_DOUBLE_EQ(comps[0].weight, 50.0);
  EXPECT_DOUBLE_EQ(comps[1].weight, 25.0);
  EXPECT_NEAR(comps[1].mean.x, 0.2, 1e-12);
}

TEST(SeededClusters, ADetectionWithTooFewParticlesGivesNoCluster) {
  KClusterizeParams params;
  params.min_particles = 5;
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  for (int i = 0; i < 4; ++i) points.push_back({{2.0 + 0.01 * i, 0.0}, 1.0});
  const auto comps = clustersAtDetections(points, std::vector<Detection>{at({0.0, 0.0}), at({2.0, 0.0})}, params);
  ASSERT_EQ(comps.size(), 1u);
  EXPECT_NEAR(comps[0].mean.x, 0.0, 1e-12);
  points.push_back({{2.04, 0.0}, 1.0});  // the fifth
  EXPECT_EQ(clustersAtDetections(points, std::vector<Detection>{at({0.0, 0.0}), at({2.0, 0.0})}, params).size(), 2u);
}

TEST(SeededClusters, ADetectionWithNoParticlesNearGivesNoCluster) {
  std::vector<WeightedPoint> points;
  addCloud(points, {0.0, 0.0});
  const auto comps =
      clustersAtDetections(points, std::vector<Detection>{at({5.0, 5.0}), at({0.0, 0.0})}, KClusterizeParams{});
  ASSERT_EQ(comps.size(), 1u);
  EXPECT_DOUBLE_EQ(comps[0].weight, 25.0);
}

TEST(SeededClusters, NoParticlesNoClusters) {
  EXPECT_TRUE(clustersAtDetections({}, std::vector<Detection>{at({0.0, 0.0})}, KClusterizeParams{}).empty());
  EXPECT_TRUE(clustersAtDetections({}, {}, KClusterizeParams{}).empty());
}

}  // namespace
}  // namespace intent::tracking
