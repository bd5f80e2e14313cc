#pragma once
// The demo site's ground truth: people walking between goals (a new goal drawn at random on
// arrival) and robots cycling through the goals clockwise, all moved by one HRVO crowd, inside
// the floor's walls. Deterministic for a given seed; time advances only through step().

#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "inference/goal_set.h"
#include "motion/hrvo_simulator.h"

namespace intent::sim {

struct DemoWorldParams {
  std::size_t people = 6;
  std::size_t robots = 1;
  double time_step_s = 1.0 / 30.0;  // one camera frame
  double person_radius_m = 0.25;
  double person_min_speed_mps = 0.9;  // each person's preferred speed is drawn in [min, max]
  double person_max_speed_mps = 1.4;
  double robot_radius_m = 0.3;
  double robot_speed_mps = 0.6;
  // An agent within this share of its goal's radius has arrived and picks its next goal (the
  // goal region is where inference considers a goal reached, so arriving well inside it).
  double arrival_fraction = 0.5;
  std::uint64_t seed = 1;  // the only source of randomness
};

struct WorldBody {
  std::size_t index = 0;  // stable for the world's lifetime
  bool robot = false;
  Vec2 position;         // m
  Vec2 velocity;         // m/s
  std::size_t goal = 0;  // index into the world's goals, where it is heading now
};

class DemoWorld {
 public:
  // Throws std::invalid_argument for fewer than two goals, an empty floor or bad parameters.
  DemoWorld(inference::Region floor, std::vector<inference::Goal> goals, std::vector<motion::WallSegment> walls,
            const DemoWorldParams& params = {});

  void step();
  // A robot driven by its own planner and base (the same code as a real robot's): it moves
  // with this velocity from the next step and people avoid it as they would anyone. It still
  // cycles the goals clockwise; bodies()[i].goal says which it is heading to.
  void driveRobot(std::size_t index, Vec2 velocity_mps);
  double time() const { return sim_.time(); }
  std::span<const WorldBody> bodies() const { return bodies_; }
  std::span<const inference::Goal> goals() const { return goals_; }

 private:
  std::size_t randomOtherGoal(std::size_t current);
  Vec2 freeSpot(double radius);
  void syncBodies();

  DemoWorldParams params_;
  inference::Region floor_;
  std::vector<inference::Goal> goals_;
  std::vector<std::size_t> clockwise_;  // goal indices in clockwise order around their centroid
  std::mt19937_64 rng_;
  motion::HrvoSimulator sim_;
  std::vector<WorldBody> bodies_;
  std::vector<std::size_t> robot_cursor_;  // per body: position in clockwise_ (robots only)
};

}  // namespace intent::sim
