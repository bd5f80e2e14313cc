#include "tracking/kalman_tracker.h"

#include <gtest/gtest.h>

#include <random>

namespace intent::tracking {
namespace {

TEST(KalmanTracker, FollowsTwoWalkersWithStableIdsAfterADelayedBirth) {
  KalmanTracker tracker;
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<std::uint64_t> ids_a, ids_b;
  for (int f = 0; f < 70; ++f) {
    const double t = f / 7.0;
    std::vector<Detection> dets{{0, {1.3 * t + noise(rng), noise(rng)}, 1.0, {}, {}, {}},
                                {0, {10.0 - 1.3 * t + noise(rng), 2.0 + noise(rng)}, 1.0, {}, {}, {}}};
    const auto tracks = tracker.update(t, dets);
    if (f == 0) {
      EXPECT_TRUE(tracks.empty()) << "reported before being seen twice";
      continue;
    }
    ASSERT_EQ(tracks.size(), 2u) << "frame " << f;
    for (const auto& tr : tracks) (tr.position_m.y < 1.0 ? ids_a : ids_b).push_back(tr.id);
    if (f > 20) {
      for (const auto& tr : tracks) EXPECT_NEAR(std::abs(tr.velocity_mps.x), 1.3, 0.3);
    }
  }
  for (auto id : ids_a) EXPECT_EQ(id, ids_a.front());
  for (auto id : ids_b) EXPECT_EQ(id, ids_b.front());
  EXPECT_NE(ids_a.front(), ids_b.front());
}

TEST(KalmanTracker, ForgetsATrackUnseenForLongerThanTheLimit) {
  KalmanTrackerParams p;
  p.max_unseen_s = 0.5;
  KalmanTracker tracker(p);
  const std::vector<Detection> one{{0, {0, 0}, 1.0, {}, {}, {}}};
  tracker.update(0.0, one);
  const auto first = tracker.update(0.1, one);
  ASSERT_EQ(first.size(), 1u);
  tracker.update(0.3, {});
  EXPECT_EQ(tracker.update(0.4, one).front().id, first.front().id);  // back within 0.5 s
  tracker.update(1.2, {});
  tracker.update(1.3, one);
  const auto again = tracker.update(1.4, one);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NE(again.front().id, first.front().id);  // gone too long: a new track
  EXPECT_THROW(tracker.update(1.4, one), std::invalid_argument);
}

}  // namespace
}  // namespace intent::tracking
