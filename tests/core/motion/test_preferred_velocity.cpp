#include "motion/preferred_velocity.h"

#include <gtest/gtest.h>

namespace intent::motion {
namespace {

TEST(PreferredVelocity, WalksAtPreferredSpeedTowardTheGoal) {
  const Vec2 v = preferredVelocity({0, 0}, {10, 0}, 1.3, 0.1);
  EXPECT_DOUBLE_EQ(v.x, 1.3);
  EXPECT_DOUBLE_EQ(v.y, 0.0);
  const Vec2 w = preferredVelocity({1, 1}, {4, 5}, 2.0, 0.25);
  EXPECT_NEAR(norm(w), 2.0, 1e-15);
  EXPECT_NEAR(det(w, Vec2{3, 4}), 0.0, 1e-15);
}

TEST(PreferredVelocity, LandsExactlyOnANearGoalInsteadOfOvershooting) {
  const double dt = 0.25;
  const Vec2 position{0.0, 0.0}, goal{0.1, 0.05};
  const Vec2 v = preferredVelocity(position, goal, 1.0, dt);
  const Vec2 landed = position + v * dt;
  EXPECT_NEAR(landed.x, goal.x, 1e-15);
  EXPECT_NEAR(landed.y, goal.y, 1e-15);
  EXPECT_LE(norm(v), 1.0);
}

TEST(PreferredVelocity, AtTheGoalItStands) { EXPECT_EQ(preferredVelocity({3, 4}, {3, 4}, 1.0, 0.1), Vec2{}); }

}  // namespace
}  // namespace intent::motion
