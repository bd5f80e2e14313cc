#include "tracking/global_fusion.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace intent::tracking {
namespace {

BeliefComponent person(Vec2 at, Vec2 velocity) {
  return {{0.5, at, {0.01, 0.0, 0.01}}, velocity};
}

TEST(GlobalFusion, TwoViewsOfTheSamePeopleGiveOneTrackEach) {
  GlobalFusion fusion;
  std::vector<std::uint64_t> first_ids;
  for (int f = 0; f < 20; ++f) {
    const double t = f / 7.0;
    const Vec2 a{1.3 * t, 0.0}, b{10.0 - 1.3 * t, 4.0};
    // Camera 1 sees both 0.3 m off where camera 0 does (calibration error).
    const std::vector<BeliefComponent> cam0{person(a, {1.3, 0}), person(b, {-1.3, 0})};
    const std::vector<BeliefComponent> cam1{person(a + Vec2{0.3, -0.1}, {1.3, 0}), person(b + Vec2{-0.2, 0.3}, {-1.3, 0})};
    fusion.receive(0, t, cam0);
    fusion.receive(1, t, cam1);
    const auto tracks = fusion.update(t);
    EXPECT_EQ(fusion.lastCameras().size(), 2u);
    if (f == 0) continue;
    ASSERT_EQ(tracks.size(), 2u) << "frame " << f;
    std::vector<std::uint64_t> ids{tracks[0].id, tracks[1].id};
    std::sort(ids.begin(), ids.end());
    if (first_ids.empty()) first_ids = ids;
    EXPECT_EQ(ids, first_ids) << "identities changed at frame " << f;
  }
}

TEST(GlobalFusion, ALateOrDeadCameraIsLeftOutNotWaitedFor) {
  GlobalFusion fusion;
  fusion.receive(0, 0.0, std::vector<BeliefComponent>{person({0, 0}, {})});
  fusion.receive(1, 0.0, std::vector<BeliefComponent>{person({5, 5}, {})});
  fusion.update(0.0);
  EXPECT_EQ(fusion.lastCameras().size(), 2u);
  fusion.receive(0, 1.0, std::vector<BeliefComponent>{person({0.1, 0}, {})});  // camera 1 went quiet
  fusion.update(1.0);
  ASSERT_EQ(fusion.lastCameras().size(), 1u);
  EXPECT_EQ(fusion.lastCameras().front(), 0);
}

}  // namespace
}  // namespace intent::tracking
