#include "motion/velocity_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace intent::motion {
namespace {

VelocityObstacle cone(Vec2 apex, double centre_angle, double half_angle) {
  return {apex,
          {std::cos(centre_angle - half_angle), std::sin(centre_angle - half_angle)},
          {std::cos(centre_angle + half_angle), std::sin(centre_angle + half_angle)}};
}

std::vector<VelocityObstacle> randomObstacles(std::mt19937_64& rng, std::size_t count) {
  std::uniform_real_distribution<double> apex(-2.0, 2.0), angle(-std::numbers::pi, std::numbers::pi), half(0.05, 1.4),
      kind(0.0, 1.0);
  std::vector<VelocityObstacle> out;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 a{apex(rng), apex(rng)};
    if (kind(rng) < 0.15) {  // half-plane, as for overlapping agents and walls
      const Vec2 n{std::cos(angle(rng)), std::sin(angle(rng))};
      const Vec2 u = normalized(n);
      out.push_back({a, perpRight(u), perpLeft(u)});
    } else {
      out.push_back(cone(a, angle(rng), half(rng)));
    }
  }
  return out;
}

bool outsideAll(const std::vector<VelocityObstacle>& obstacles, Vec2 v) {
  for (const auto& vo : obstacles)
    if (contains(vo, v)) return false;
  return true;
}

TEST(SelectVelocity, NoObstaclesGivesThePreferredVelocity) {
  SelectionScratch scratch;
  const auto r = selectVelocity({}, {0.3, -0.4}, 2.0, scratch);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.velocity, (Vec2{0.3, -0.4}));
}

TEST(SelectVelocity, ShortensAPreferredVelocityAboveMaxSpeed) {
  SelectionScratch scratch;
  const auto r = selectVelocity({}, {3.0, 4.0}, 2.0, scratch);
  EXPECT_NEAR(r.velocity.x, 1.2, 1e-15);
  EXPECT_NEAR(r.velocity.y, 1.6, 1e-15);
}

TEST(SelectVelocity, ProjectsOntoTheNearerLegOfASingleCone) {
  SelectionScratch scratch;
  const VelocityObstacle vo = cone({0, 0}, 0.0, std::numbers::pi / 6);
  const auto r = selectVelocity(std::vector{vo}, {1.0, 0.1}, 2.0, scratch);
  ASSERT_TRUE(r.valid);
  // Nearest point of the ccw leg (angle +30 deg) to (1, 0.1).
  const double t = dot(Vec2{1.0, 0.1}, vo.side2);
  EXPECT_NEAR(r.velocity.x, t * vo.side2.x, 1e-12);
  EXPECT_NEAR(r.velocity.y, t * vo.side2.y, 1e-12);
}

TEST(SelectVelocity, FastSearchEqualsExhaustiveSearchBitForBit) {
  std::mt19937_64 rng(2015);
  std::uniform_real_distribution<double> pref(-2.5, 2.5);
  SelectionScratch a, b;
  int fallbacks = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const auto obstacles = randomObstacles(rng, static_cast<std::size_t>(trial % 13));
    const Vec2 preferred{pref(rng), pref(rng)};
    const auto fast = selectVelocity(obstacles, preferred, 2.0, a);
    const auto full = selectVelocityExhaustive(obstacles, preferred, 2.0, b);
    ASSERT_EQ(fast.valid, full.valid) << "trial " << trial;
    ASSERT_EQ(fast.velocity, full.velocity) << "trial " << trial;
    if (!fast.valid) ++fallbacks;
  }
  EXPECT_GT(fallbacks, 10);  // the sample does exercise the boxed-in case
}

TEST(SelectVelocity, FastEqualsExhaustiveNearTies) {
  // The hard case for pruning: every apex within rounding distance of the preferred velocity,
  // as for neighbours walking alongside (the circle crowd produces these constantly).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> tiny(-1e-15, 1e-15), angle(-std::numbers::pi, std::numbers::pi),
      half(0.05, 1.4);
  SelectionScratch a, b;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec2 preferred{-0.9999999999497442 + tiny(rng), 1.0025548e-05 + tiny(rng)};
    std::vector<VelocityObstacle> obstacles;
    for (int k = 0; k < 2 + trial % 9; ++k)
      obstacles.push_back(cone(preferred + Vec2{tiny(rng), tiny(rng)}, angle(rng), half(rng)));
    const auto fast = selectVelocity(obstacles, preferred, 2.0, a);
    const auto full = selectVelocityExhaustive(obstacles, preferred, 2.0, b);
    ASSERT_EQ(fast.valid, full.valid) << "trial " << trial;
    ASSERT_EQ(fast.velocity, full.velocity) << "trial " << trial;
  }
}

TEST(SharedSelection, GivesSelectVelocitysAnswerForEveryPreferredVelocity) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> pref(-2.5, 2.5);
  SelectionScratch scratch;
  SharedSelection shared;
  int fallbacks = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const auto obstacles = randomObstacles(rng, static_cast<std::size_t>(trial % 12));
    shared.prepare(obstacles, 2.0);
    for (int g = 0; g < 20; ++g) {
      const Vec2 preferred{pref(rng), pref(rng)};
      const auto alone = selectVelocity(obstacles, preferred, 2.0, scratch);
      const auto together = shared.select(preferred);
      ASSERT_EQ(together.valid, alone.valid) << trial << "/" << g;
      ASSERT_EQ(together.velocity, alone.velocity) << trial << "/" << g;
      if (!alone.valid) ++fallbacks;
    }
  }
  EXPECT_GT(fallbacks, 10);
}

TEST(SelectVelocity, IsTheNearestCollisionFreeVelocityInTheSpeedDisc) {
  // Against a dense grid of velocities: no collision-free grid point is noticeably nearer to
  // the preferred velocity than the answer, and the answer itself is collision free.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pref(-2.0, 2.0);
  SelectionScratch scratch;
  const double max_speed = 2.0, step = 0.01;
  int checked = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const auto obstacles = randomObstacles(rng, 1 + static_cast<std::size_t>(trial % 6));
    const Vec2 preferred{pref(rng), pref(rng)};
    const auto r = selectVelocity(obstacles, preferred, max_speed, scratch);
    if (!r.valid) continue;
    ++checked;
    // On the boundary of its own obstacles; nudged by rounding at most.
    for (const auto& vo : obstacles) EXPECT_LE(penetration(vo, r.velocity), 1e-9);
    EXPECT_LE(norm(r.velocity), max_speed + 1e-12);
    const double answer = norm(r.velocity - preferred);
    for (double x = -max_speed; x <= max_speed; x += step) {
      for (double y = -max_speed; y <= max_speed; y += step) {
        const Vec2 v{x, y};
        if (normSq(v) > max_speed * max_speed || !outsideAll(obstacles, v)) continue;
        ASSERT_GE(norm(v - preferred), answer - 1e-9)
            << "trial " << trial << ": (" << x << ", " << y << ") is nearer and free";
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(SelectVelocity, BoxedInFallsBackToTheLeastPenetratingCandidate) {
  // Four wide cones whose apexes sit behind the origin cover the whole speed disc.
  std::vector<VelocityObstacle> obstacles;
  for (int k = 0; k < 4; ++k) {
    const double axis = k * std::numbers::pi / 2;
    obstacles.push_back(cone({-0.5 * std::cos(axis), -0.5 * std::sin(axis)}, axis, std::numbers::pi / 3));
  }
  SelectionScratch scratch;
  const auto r = selectVelocity(obstacles, {1.0, 0.2}, 2.0, scratch);
  EXPECT_FALSE(r.valid);
  double worst = 0.0;
  for (const auto& vo : obstacles) worst = std::max(worst, penetration(vo, r.velocity));
  std::vector<VelocityCandidate> all;
  enumerateCandidates(obstacles, {1.0, 0.2}, 2.0, all);
  for (const auto& c : all) {
    double w = 0.0;
    for (std::uint32_t m = 0; m < obstacles.size(); ++m)
      if (m != c.obstacle_a && m != c.obstacle_b) w = std::max(w, penetration(obstacles[m], c.velocity));
    EXPECT_GE(w, worst - 1e-12);
  }
  EXPECT_GT(worst, 0.0);
}

}  // namespace
}  // namespace intent::motion
