#include "sim/demo_world.h"

#include "planning/goal_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace intent::sim {

namespace {

motion::AgentParams bodyParams(double radius, double speed, double goal_radius) {
  motion::AgentParams p;
  p.radius_m = radius;
  p.preferred_speed_mps = speed;
  p.max_speed_mps = std::max(speed * 1.5, speed + 0.2);
  p.max_acceleration_mps2 = 3.0;
  p.goal_radius_m = goal_radius;
  p.neighbour_distance_m = 5.0;
  p.max_neighbours = 8;
  return p;
}

}  // namespace

DemoWorld::DemoWorld(inference::Region floor, std::vector<inference::Goal> goals,
                     std::vector<motion::WallSegment> walls, const DemoWorldParams& params)
    : params_(params),
      floor_(floor),
      goals_(std::move(goals)),
      rng_(params.seed),
      sim_(motion::SimulatorParams{params.time_step_s, motion::SelectionMethod::kFast}) {
  if (goals_.size() < 2) throw std::invalid_argument("DemoWorld needs at least two goals");
  inference::validateGoals(goals_);
  if (!(floor_.max.x > floor_.min.x && floor_.max.y > floor_.min.y))
    throw std::invalid_argument("DemoWorld floor is empty");
  if (!(params_.person_min_speed_mps > 0.0 && params_.person_max_speed_mps >= params_.person_min_speed_mps))
    throw std::invalid_argument("DemoWorldParams person speeds out of range");
  if (!(params_.robot_speed_mps > 0.0)) throw std::invalid_argument("DemoWorldParams.robot_speed_mps must be > 0");

  std::vector<Vec2> goal_positions;
  for (const auto& g : goals_) goal_positions.push_back(g.position);
  clockwise_ = planning::clockwiseOrder(goal_positions);

  for (const auto& w : walls) sim_.addWall(w);

  std::uniform_real_distribution<double> speed(params_.person_min_speed_mps, params_.person_max_speed_mps);
  const std::size_t total = params_.people + params_.robots;
  robot_cursor_.assign(total, 0);
  for (std::size_t i = 0; i < total; ++i) {
    const bool robot = i >= params_.people;
    const double radius = robot ? params_.robot_radius_m : params_.person_radius_m;
    WorldBody body;
    body.index = i;
    body.robot = robot;
    if (robot) {
      // Robots start at successive goals of the cycle, heading for the next one.
      const std::size_t r = i - params_.people;
      const std::size_t at = r % clockwise_.size();
      robot_cursor_[i] = (at + 1) % clockwise_.size();
      body.goal = clockwise_[robot_cursor_[i]];
      body.position = freeSpot(radius);
    } else {
      body.position = freeSpot(radius);
      body.goal = randomOtherGoal(goals_.size());
    }
    const double pref = robot ? params_.robot_speed_mps : speed(rng_);
    motion::AgentState state;
    state.position = body.position;
    state.goal = goals_[body.goal].position;
    state.params = bodyParams(radius, pref, goals_[body.goal].radius_m * params_.arrival_fraction);
    sim_.addAgent(state);
    bodies_.push_back(body);
  }
}

std::size_t DemoWorld::randomOtherGoal(std::size_t current) {
  // current == goals_.size() means "none yet": any goal will do.
  const std::size_t choices = current < goals_.size() ? goals_.size() - 1 : goals_.size();
  std::uniform_int_distribution<std::size_t> pick(0, choices - 1);
  std::size_t g = pick(rng_);
  if (current < goals_.size() && g >= current) ++g;
  return g;
}

Vec2 DemoWorld::freeSpot(double radius) {
  // Rejection sampling away from the walls and from everyone placed so far; the floor of a demo
  // site is far from full, so a few hundred tries always suffice (the last try is kept anyway).
  std::uniform_real_distribution<double> x(floor_.min.x + radius + 0.1, floor_.max.x - radius - 0.1);
  std::uniform_real_distribution<double> y(floor_.min.y + radius + 0.1, floor_.max.y - radius - 0.1);
  Vec2 p;
  for (int attempt = 0; attempt < 500; ++attempt) {
    p = {x(rng_), y(rng_)};
    bool clear = true;
    for (const auto& b : bodies_) {
      const double min_gap = radius + sim_.agent(b.index).params.radius_m + 0.2;
      if (normSq(b.position - p) < min_gap * min_gap) clear = false;
    }
    if (clear) break;
  }
  return p;
}

void DemoWorld::step() {
  sim_.step();
  for (auto& b : bodies_) {
    if (!sim_.reachedGoal(b.index)) continue;
    if (b.robot) {
      robot_cursor_[b.index] = (robot_cursor_[b.index] + 1) % clockwise_.size();
      b.goal = clockwise_[robot_cursor_[b.index]];
    } else {
      b.goal = randomOtherGoal(b.goal);
    }
    sim_.setGoal(b.index, goals_[b.goal].position);
  }
  syncBodies();
}

void DemoWorld::driveRobot(std::size_t index, Vec2 velocity_mps) {
  if (index >= bodies_.size() || !bodies_[index].robot)
    throw std::invalid_argument("DemoWorld::driveRobot: body " + std::to_string(index) + " is not a robot");
  sim_.setDrivenVelocity(index, velocity_mps);
}

void DemoWorld::syncBodies() {
  for (auto& b : bodies_) {
    b.position = sim_.agent(b.index).position;
    b.velocity = sim_.agent(b.index).velocity;
  }
}

}  // namespace intent::sim
