// A clock tick's robots. The fleet (robots/robot_fleet.h) plans every robot of the site, the
// demo world's and the DDS ones alike: through the people the pipeline perceives (fused tracks,
// moving along their predicted paths) and the other robots. The demo world's robots feed the
// fleet their poses at this tick's site time, as a DDS robot's are fed on arrival (with the
// velocity the world gave them, which a simulation knows exactly), and carry their commands
// out through the omnidirectional base model, which turns a command into the velocity the robot
// really reaches; the world then moves them, and its people avoid them as they would a real one.
// The DDS robots' commands go out with the tick (lastCommands()), which the bridge publishes.

#include <map>

#include "pipeline/pipeline.h"
#include "planning/omni_base.h"
#include "planning/robot_planner.h"

namespace intent::server {

void Pipeline::commandRobots() {
  std::map<std::string, const sim::WorldBody*> body_of;  // the demo world's robots, by site id
  if (world_)
    for (const auto& body : world_->bodies()) {
      if (!body.robot) continue;
      const std::string id = robotId(body.index);
      body_of[id] = &body;
      fleet_->observeSimulated(id, body.position, body.velocity, time());
      fleet_->steerTo(id, world_->goals()[body.goal].position);
    }
  std::map<std::uint64_t, const inference::PredictedPath*> path_of;
  for (const auto& p : inference_->paths()) path_of[p.id] = &p;
  FleetTick tick;
  tick.stamp_s = time();
  tick.dt_s = 1.0 / site_.rates.tracking_hz;
  tick.prediction_step_s = site_.params.prediction_step_s;
  const double person_radius_m = planning::PlannerParams{}.person_radius_m;
  for (const auto& t : tracks_) {
    // A track on a DDS robot is that robot (as goal inference takes it); the fleet drops each
    // robot's own track from what it plans against.
    if (fleet_->onRobot(t.position_m, time(), "dds")) continue;
    const auto p = path_of.find(t.id);
    tick.people.push_back({t.position_m, t.velocity_mps,
                           p != path_of.end() ? p->second->positions : std::vector<Vec2>{}, person_radius_m});
  }
  // Recorded like every command (/intent/commands), stamped with this tick: the world step of
  // this tick carries the simulated ones out.
  commands_ = fleet_->commandAll(tick);
  for (const auto& c : commands_) {
    const auto body = body_of.find(c.robot);
    if (body == body_of.end()) continue;  // a DDS robot: the bridge publishes its command
    const RobotConfig* config = nullptr;
    for (const auto& r : site_.robots)
      if (r.id == c.robot) config = &r;
    const planning::OmniBaseLimits base{config->speed_mps, fleet_->params().max_acceleration_mps2};
    const auto next =
        planning::stepOmniBase({body->second->position, body->second->velocity}, c.velocity, tick.dt_s, base);
    world_->driveRobot(body->second->index, next.velocity);
  }
}

std::optional<Vec2> Pipeline::commandTo(const std::string& robot) const {
  for (const auto& c : commands_)
    if (c.robot == robot) return c.velocity;
  return std::nullopt;
}

}  // namespace intent::server
