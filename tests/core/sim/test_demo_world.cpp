#include <gtest/gtest.h>

#include "sim/demo_world.h"
#include "sim/simulated_camera.h"

namespace intent::sim {
namespace {

std::vector<inference::Goal> labGoals() {
  return {{1, "door", {1.0, 1.0}, 0.6}, {2, "desk", {7.0, 1.2}, 0.6}, {3, "coffee", {4.0, 5.0}, 0.6}};
}

std::vector<motion::WallSegment> box() {
  return {{{0, 0}, {8, 0}}, {{8, 0}, {8, 6}}, {{8, 6}, {0, 6}}, {{0, 6}, {0, 0}}};
}

DemoWorld lab(std::uint64_t seed) {
  DemoWorldParams p;
  p.seed = seed;
  return DemoWorld({{0, 0}, {8, 6}}, labGoals(), box(), p);
}

TEST(DemoWorld, SameSeedSameWorldBitForBit) {
  DemoWorld a = lab(5), b = lab(5);
  for (int i = 0; i < 600; ++i) a.step(), b.step();
  for (std::size_t i = 0; i < a.bodies().size(); ++i) {
    EXPECT_EQ(a.bodies()[i].position, b.bodies()[i].position);
    EXPECT_EQ(a.bodies()[i].goal, b.bodies()[i].goal);
  }
}

TEST(DemoWorld, PeopleReachGoalsAndPickAnotherOneRobotCyclesClockwise) {
  DemoWorld w = lab(3);
  const std::size_t robot = w.bodies().size() - 1;
  ASSERT_TRUE(w.bodies()[robot].robot);
  std::vector<std::size_t> robot_goals{w.bodies()[robot].goal};
  std::size_t person_changes = 0;
  std::vector<std::size_t> last(w.bodies().size());
  for (std::size_t i = 0; i < last.size(); ++i) last[i] = w.bodies()[i].goal;
  double min_gap = 1e9;
  for (int step = 0; step < 30 * 90; ++step) {  // 90 s
    w.step();
    for (const auto& b : w.bodies()) {
      EXPECT_GE(b.position.x, 0.0);
      EXPECT_LE(b.position.x, 8.0);
      EXPECT_GE(b.position.y, 0.0);
      EXPECT_LE(b.position.y, 6.0);
      if (b.goal != last[b.index]) {
        EXPECT_NE(b.goal, last[b.index]);  // a new goal is another goal
        if (!b.robot) ++person_changes;
        else robot_goals.push_back(b.goal);
        last[b.index] = b.goal;
      }
    }
    for (std::size_t i = 0; i < w.bodies().size(); ++i)
      for (std::size_t j = i + 1; j < w.bodies().size(); ++j)
        min_gap = std::min(min_gap, norm(w.bodies()[i].position - w.bodies()[j].position));
  }
  EXPECT_GE(person_changes, 12u);
  ASSERT_GE(robot_goals.size(), 4u);
  // Clockwise around the goals' centroid (4, 2.4): door (1,1) -> coffee (4,5) -> desk (7,1.2).
  const std::vector<std::size_t> cycle{0, 2, 1};
  for (std::size_t k = 1; k < robot_goals.size(); ++k) {
    const auto at = std::find(cycle.begin(), cycle.end(), robot_goals[k - 1]) - cycle.begin();
    EXPECT_EQ(robot_goals[k], cycle[(static_cast<std::size_t>(at) + 1) % 3]);
  }
  EXPECT_GT(min_gap, 0.3);  // HRVO keeps people (radius 0.25 m) from walking through each other
}

SimulatedCameraParams overhead() {
  SimulatedCameraParams p;
  p.foot_m = {0, 0};
  p.height_m = 3.0;
  p.field_of_view = {{-5, -5}, {5, 5}};
  p.noise_std_m = 0.0;
  p.miss_probability = 0.0;
  p.false_positives_per_frame = 0.0;
  return p;
}

TEST(SimulatedCamera, SeesOnlyItsViewAndNobodyHiddenBehindSomeoneNearer) {
  SimulatedCamera cam(overhead());
  // (4, 0) is behind (3, 0) seen from the foot point: a 1.7 m head at 3 m reaches the ground at
  // 3 * 3 / 1.3 = 6.9 m. (0, 3) is clear, (9, 0) is out of view.
  const std::vector<Vec2> people{{3, 0}, {4, 0}, {0, 3}, {9, 0}};
  const auto seen = cam.observe(people);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].ground_m, Vec2(3, 0));
  EXPECT_EQ(seen[1].ground_m, Vec2(0, 3));
  EXPECT_TRUE(cam.occluded(people, 1));
  EXPECT_FALSE(cam.occluded(people, 0));
}

TEST(SimulatedCamera, NoiseMissesAndClutterAtTheirRates) {
  auto p = overhead();
  p.noise_std_m = 0.1;
  p.miss_probability = 0.2;
  p.false_positives_per_frame = 0.5;
  SimulatedCamera cam(p);
  const std::vector<Vec2> person{{1, 1}};
  std::size_t hits = 0, clutter = 0;
  double sq = 0.0;
  for (int f = 0; f < 4000; ++f)
    for (const auto& d : cam.observe(person)) {
      if (d.score == 1.0) ++hits, sq += normSq(d.ground_m - person[0]);
      else ++clutter;
    }
  EXPECT_NEAR(static_cast<double>(hits) / 4000.0, 0.8, 0.03);
  EXPECT_NEAR(static_cast<double>(clutter) / 4000.0, 0.5, 0.05);
  EXPECT_NEAR(std::sqrt(sq / static_cast<double>(hits) / 2.0), 0.1, 0.01);
  EXPECT_THROW(SimulatedCamera([] {
                 auto bad = overhead();
                 bad.height_m = 1.0;
                 return bad;
               }()),
               std::invalid_argument);
}

}  // namespace
}  // namespace intent::sim
