#include "tracking/local_tracker.h"

#include <gtest/gtest.h>

#include <random>

namespace intent::tracking {
namespace {

std::vector<std::vector<Detection>> twoWalkers(int frames) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<std::vector<Detection>> out;
  for (int f = 0; f < frames; ++f) {
    const double t = f / 7.0;
    out.push_back({{0, {1.3 * t + noise(rng), noise(rng)}, 1.0, {}, {}, {}},
                   {0, {12.0 - 1.3 * t + noise(rng), 3.0 + noise(rng)}, 1.0, {}, {}, {}}});
  }
  return out;
}

TEST(LocalTracker, FollowsTwoWalkersWithOneComponentAndOneIdEach) {
  LocalTracker tracker;
  const auto frames = twoWalkers(60);
  std::vector<std::uint64_t> ids_a, ids_b;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto tracks = tracker.update(static_cast<double>(f) / 7.0, frames[f]);
    if (f < 2) continue;
    EXPECT_EQ(tracker.belief().size(), 2u) << "frame " << f;
    ASSERT_EQ(tracks.size(), 2u) << "frame " << f;
    for (const auto& t : tracks) (t.position_m.y < 1.5 ? ids_a : ids_b).push_back(t.id);
    if (f > 20) {
      for (const auto& t : tracks) EXPECT_NEAR(std::abs(t.velocity_mps.x), 1.3, 0.5) << "frame " << f;
    }
  }
  for (auto id : ids_a) EXPECT_EQ(id, ids_a.front());
  for (auto id : ids_b) EXPECT_EQ(id, ids_b.front());
}

TEST(LocalTracker, SeededWithDetectionsItKeepsApartTwoPeopleCloserThanTheClusterScale) {
  // Two people walking side by side 0.35 m apart, less than q (0.8 m): KClusterize alone sees one
  // cloud; seeded with the detections, the filter keeps two components.
  const auto count = [](bool seeded) {
    LocalTrackerParams params;
    params.seed_with_detections = seeded;
    LocalTracker tracker(params);
    std::size_t components = 0;
    for (int f = 0; f < 20; ++f) {
      const double t = f / 7.0;
      const std::vector<Detection> dets{{0, {1.3 * t, 0.0}, 1.0, {}, {}, {}}, {0, {1.3 * t, 0.35}, 1.0, {}, {}, {}}};
      tracker.update(t, dets);
      components = tracker.belief().size();
    }
    return components;
  };
  EXPECT_EQ(count(true), 2u);
  EXPECT_EQ(count(false), 1u);
}

TEST(LocalTracker, IsAPureFunctionOfItsInputsAndSeed) {
  const auto frames = twoWalkers(20);
  LocalTracker a, b;
  LocalTrackerParams other;
  other.seed = 99;
  LocalTracker c(other);
  bool differs = false;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const double t = static_cast<double>(f) / 7.0;
    a.update(t, frames[f]);
    b.update(t, frames[f]);
    c.update(t, frames[f]);
    ASSERT_EQ(a.particles().size(), b.particles().size());
    for (std::size_t i = 0; i < a.particles().size(); ++i) {
      ASSERT_EQ(a.particles()[i].position, b.particles()[i].position);
      differs |= !(a.particles()[i].position == c.particles()[i].position);
    }
  }
  EXPECT_TRUE(differs) << "the seed changes nothing";
}

TEST(LocalTracker, RejectsStampsThatDoNotAdvance) {
  LocalTracker tracker;
  tracker.update(1.0, {});
  EXPECT_THROW(tracker.update(1.0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::tracking
