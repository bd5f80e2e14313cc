#include "motion/velocity_obstacle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace intent::motion {
namespace {

// Distance from point p to the line through a with direction d (unit).
double lineDistance(Vec2 p, Vec2 a, Vec2 d) { return std::abs(det(d, p - a)); }

TEST(NeighbourObstacle, ConeOpensTowardTheNeighbourWithHalfAngleAsinROverD) {
  // The sign trap: the obstacle must hold the velocities that move j toward k (p_k - p_j).
  const AgentKinematics self{{0, 0}, {0, 0}, {1, 0}, 0.5};
  const AgentKinematics other{{4, 0}, {0, 0}, {-1, 0}, 0.5};
  const NeighbourObstacle ob = neighbourObstacle(self, other, 0.0, 0.1, 1.0);
  EXPECT_FALSE(ob.overlapping);
  EXPECT_EQ(ob.relative_position, (Vec2{4, 0}));
  const VelocityObstacle vo = ob.forPreferredVelocity(self.preferred_velocity);
  EXPECT_TRUE(contains(vo, {1.0, 0.0}));    // straight at the neighbour
  EXPECT_FALSE(contains(vo, {-1.0, 0.0}));  // away from it
  EXPECT_FALSE(contains(vo, {0.0, 1.0}));   // sideways
  const double half_angle = std::asin(1.0 / 4.0);
  EXPECT_NEAR(std::atan2(vo.side1.y, vo.side1.x), -half_angle, 1e-15);
  EXPECT_NEAR(std::atan2(vo.side2.y, vo.side2.x), half_angle, 1e-15);
}

TEST(NeighbourObstacle, HybridApexIsWhereAVoLegMeetsTheOppositeRvoLeg) {
  const AgentKinematics self{{0, 0}, {0.7, 0.2}, {1, 0.3}, 0.4};
  const AgentKinematics other{{3, 1}, {-0.5, 0.1}, {-1, -0.2}, 0.6};
  const NeighbourObstacle ob = neighbourObstacle(self, other, 0.0, 0.1, 1.0);
  const Vec2 vo_apex = other.velocity;
  const Vec2 rvo_apex = 0.5 * (self.velocity + other.velocity);
  // ccw: on the VO's clockwise leg and the RVO's counter-clockwise leg.
  EXPECT_NEAR(lineDistance(ob.apex_if_ccw, vo_apex, ob.side1), 0.0, 1e-12);
  EXPECT_NEAR(lineDistance(ob.apex_if_ccw, rvo_apex, ob.side2), 0.0, 1e-12);
  // cw: on the VO's counter-clockwise leg and the RVO's clockwise leg.
  EXPECT_NEAR(lineDistance(ob.apex_if_cw, vo_apex, ob.side2), 0.0, 1e-12);
  EXPECT_NEAR(lineDistance(ob.apex_if_cw, rvo_apex, ob.side1), 0.0, 1e-12);
}

TEST(NeighbourObstacle, ApexFollowsTheSideOfTheRelativePreferredVelocity) {
  const AgentKinematics self{{0, 0}, {1, 0}, {1, 0.2}, 0.5};
  const AgentKinematics other{{5, 0}, {-1, 0}, {-1, 0}, 0.5};
  const NeighbourObstacle ob = neighbourObstacle(self, other, 0.0, 0.1, 1.0);
  // Relative preferred velocity (2, 0.2) is counter-clockwise of the centre line (+x).
  EXPECT_EQ(ob.forPreferredVelocity({1, 0.2}).apex, ob.apex_if_ccw);
  EXPECT_EQ(ob.forPreferredVelocity({1, -0.2}).apex, ob.apex_if_cw);
  // The side j is on gets the reciprocal (RVO) leg: passing on its chosen side costs half.
  const VelocityObstacle ccw = ob.forPreferredVelocity({1, 0.2});
  const Vec2 rvo_apex = 0.5 * (self.velocity + other.velocity);
  EXPECT_NEAR(lineDistance(ccw.apex, rvo_apex, ccw.side2), 0.0, 1e-12);
}

TEST(NeighbourObstacle, OverlappingDiscsGetAHalfPlanePushingApartByHalfTheOverlap) {
  const double dt = 0.25;
  const AgentKinematics self{{0, 0}, {0, 0}, {1, 0}, 1.0};
  const AgentKinematics other{{1.5, 0}, {0, 0}, {-1, 0}, 1.0};
  const NeighbourObstacle ob = neighbourObstacle(self, other, 0.0, dt, 1.0);
  ASSERT_TRUE(ob.overlapping);
  const VelocityObstacle vo = ob.forPreferredVelocity({1, 0});
  const double overlap = 2.0 - 1.5;
  const double backoff = 0.5 * overlap / dt;  // m/s away from the neighbour
  EXPECT_TRUE(contains(vo, {0.0, 0.0}));
  EXPECT_TRUE(contains(vo, {-backoff + 1e-9, 3.0}));
  EXPECT_FALSE(contains(vo, {-backoff - 1e-9, -3.0}));
}

TEST(NeighbourObstacle, UncertaintyOffsetMovesEveryLegOutwardByTheOffset) {
  const AgentKinematics self{{0, 0}, {0.3, 0.1}, {1, 0}, 0.5};
  const AgentKinematics other{{4, 1}, {-0.2, 0}, {-1, 0}, 0.5};
  const NeighbourObstacle plain = neighbourObstacle(self, other, 0.0, 0.1, 1.0);
  const NeighbourObstacle wide = neighbourObstacle(self, other, 0.25, 0.1, 1.0);
  for (Vec2 pref : {Vec2{1, 0.5}, Vec2{1, -0.5}}) {
    const VelocityObstacle a = plain.forPreferredVelocity(pref);
    const VelocityObstacle b = wide.forPreferredVelocity(pref);
    EXPECT_NEAR(lineDistance(a.apex, b.apex, b.side1), 0.25, 1e-12);
    EXPECT_NEAR(lineDistance(a.apex, b.apex, b.side2), 0.25, 1e-12);
    EXPECT_TRUE(contains(b, a.apex));
  }
}

TEST(Penetration, IsTheDistanceToTheNearestLeg) {
  const VelocityObstacle vo{{0, 0}, normalized({1, -1}), normalized({1, 1})};
  EXPECT_EQ(penetration(vo, {-1, 0}), 0.0);
  EXPECT_NEAR(penetration(vo, {2, 0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(penetration(vo, {2, 1}), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(WallObstacle, LimitsTheClosingSpeedToReachTheWallNoSoonerThanTheHorizon) {
  const WallSegment wall{{-5, 2}, {5, 2}};
  const VelocityObstacle vo = wallObstacle({0, 0}, 0.5, wall, 2.0, 0.0, 0.1);
  // Clearance 1.5 m, horizon 2 s: at most 0.75 m/s toward the wall.
  EXPECT_FALSE(contains(vo, {0.0, 0.74}));
  EXPECT_TRUE(contains(vo, {0.0, 0.76}));
  EXPECT_FALSE(contains(vo, {1.9, 0.0}));  // along the wall is free
  EXPECT_FALSE(contains(vo, {0.0, -1.0}));
}

TEST(WallObstacle, AnAgentInsideAWallIsPushedOutWithinOneStep) {
  const WallSegment wall{{-5, 0.3}, {5, 0.3}};
  const double dt = 0.1;
  const VelocityObstacle vo = wallObstacle({0, 0}, 0.5, wall, 2.0, 0.0, dt);
  // 0.2 m of overlap: must move away at >= 2 m/s.
  EXPECT_TRUE(contains(vo, {0.0, -1.9}));
  EXPECT_FALSE(contains(vo, {0.0, -2.1}));
}

}  // namespace
}  // namespace intent::motion
