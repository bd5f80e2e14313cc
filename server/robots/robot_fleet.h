#pragma once
// Every robot of the site, whatever its source, planned in one place by one set of rules:
//
//   poses      each robot's latest pose and its stamp: a DDS robot's from rt/<robot>/amcl_pose
//              as the pipeline takes them in, its velocity measured from them
//              (pose_velocity.h); a simulated robot's from the demo world at every clock tick,
//              with the exact velocity the world gave it
//   freshness  a pose older than the site's camera_stale_after_s of site time is stale
//   limits     radius and speed from the site file; acceleration and margins in FleetParams
//   plans      a DDS robot's goal plan (REST, or the driving server's on a hot standby); a
//              simulated robot walks the demo world's goals, which the world chooses
//   commands   commandAll(): at a tick, the core HRVO planner (planning/floor_guard.h) for every
//              robot, each seeing the people with their predicted paths and the other robots
//              with their configured radius and measured velocity. A robot with no pose, a
//              stale pose or a stop plan gets zero.
//
// One clock: site time. Poses are stamped with the site time at which the pipeline took them
// and commandAll() runs at the pipeline's clock ticks, so freshness is judged on the same clock
// as the people the robot is planned against and as the cameras' staleness; and a recording
// reprocessed makes the same decisions as the live run did (wall time would differ between
// the two, and would call a robot fresh while the pipeline, stalled, plans nothing for it).
//
// Thread-safe (one mutex): the pipeline thread feeds poses and plans, HTTP threads set plans
// and read statuses, the DDS bridge's thread shares plans and says whether this server drives.

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "planning/floor_guard.h"
#include "planning/goal_plan.h"
#include "planning/robot_planner.h"
#include "robots/pose_velocity.h"
#include "robots/robot_command.h"
#include "robots/robot_control.h"
#include "site/site_config.h"

namespace intent::server {

struct FleetParams {
  double max_acceleration_mps2 = 1.0;  // every robot's planner limit (the site gives radius and speed)
  // m: a plan's goal is reached within the planner's goal radius plus this, and a cycle moves on.
  double goal_reach_margin_m = 0.05;
  // m: a person track within a robot's radius plus this is that robot (the cameras see it too).
  double own_track_margin_m = 0.3;
  PoseVelocityParams velocity{};
};

// What one planning tick is given: the time and the people as the pipeline perceives them.
struct FleetTick {
  double stamp_s = 0.0;                        // site time of the tick, s
  double dt_s = 0.1;                           // until the next tick: the command period, s
  double prediction_step_s = 0.2;              // spacing of the people's predicted paths, s
  std::vector<planning::PlannedAgent> people;  // fused tracks moving along their predicted paths
};

// A robot as the others (and goal inference) see it.
struct FleetRobotView {
  std::string id;
  std::string source;  // "simulated" | "dds"
  Vec2 position;       // m, the latest pose
  Vec2 velocity;       // m/s, measured from its poses
  double radius_m = 0.3;
};

class RobotFleet {
 public:
  explicit RobotFleet(const SiteConfig& site, FleetParams params = {});

  // A pose of robot `id` taken at site time arrived_s; source_stamp_s is the pose's own stamp
  // (the robot's clock), which measures the velocity better than arrival times when given.
  // false: an older pose than the newest (dropped, counted). Throws std::invalid_argument for
  // a robot the site does not have.
  bool observePose(const std::string& id, Vec2 position_m, double arrived_s,
                   std::optional<double> source_stamp_s = std::nullopt);
  // A simulated robot's pose at site time stamp_s, with the velocity its world gave it. A
  // simulation knows it exactly: measured again from its positions it would differ in the last
  // bits, which the HRVO rollouts of prediction amplify (the demo's golden snapshots would move).
  bool observeSimulated(const std::string& id, Vec2 position_m, Vec2 velocity_mps, double stamp_s);
  std::optional<Vec2> position(const std::string& id) const;  // m, the latest pose; nullopt before one
  // The measured velocity, m/s (zero before two poses).
  Vec2 velocity(const std::string& id) const;
  // A simulated robot's goal, chosen by the demo world (it walks the site's goals clockwise):
  // its plan reads "cycle" and the fleet does not advance it.
  void steerTo(const std::string& id, Vec2 goal_m);
  // A DDS robot's plan; false when the robot does not exist or is not commanded by plans.
  bool setPlan(const std::string& id, planning::GoalPlan plan);
  std::optional<planning::GoalPlan> planOf(const std::string& id) const;
  // Whether this server commands the DDS robots now (default true). A hot standby that does not
  // drive plans nothing for them and advances none of their plans: the driving server does,
  // and shares its plans.
  void setExternalDriven(bool driven);

  // One planning tick for every robot, in site order. Simulated robots always (the demo world
  // is this process's); DDS robots while driven.
  std::vector<RobotCommand> commandAll(const FleetTick& tick);
  // A robot's last command is zero from now (a stop sent at once by the transport).
  void noteStopped(const std::string& id);

  // Robots with a fresh pose at site time now_s.
  std::vector<FleetRobotView> freshRobots(double now_s) const;
  // Robots with a pose, fresh or not (as last seen).
  std::vector<FleetRobotView> posedRobots() const;
  // Whether a person track at `position` is a fresh robot's own (source: "" any, or only that source).
  bool onRobot(Vec2 position_m, double now_s, const std::string& source = "") const;
  // For GET /v1/robots, at the latest site time the fleet has seen.
  std::vector<RobotStatus> statuses(const std::string& source) const;
  std::uint64_t posesOutOfOrder() const;
  const FleetParams& params() const { return params_; }

 private:
  struct Robot {
    Robot(RobotConfig c, PoseVelocityParams velocity) : config(std::move(c)), poses(velocity) {}
    RobotConfig config;
    PoseVelocity poses;
    std::optional<double> arrived_s;  // site time the newest pose was taken
    planning::GoalPlan plan = planning::GoalPlan::stop();
    bool steered = false;                // its goal is the demo world's
    std::optional<Vec2> known_velocity;  // m/s, a simulated robot's, from its world
    Vec2 command;                        // m/s, the last command
    planning::FloorCheck floor;
    bool floor_known = false;
  };
  bool fresh(const Robot& r, double now_s) const;  // mutex held
  static FleetRobotView view(const Robot& r);      // r has a pose
  static Vec2 velocityOf(const Robot& r);          // known, else measured from its poses
  planning::RobotLimits limits(const Robot& r) const;
  // mutex held: one robot's command at the tick, against the people and the other robots.
  Vec2 commandOne(Robot& r, const FleetTick& tick);
  Robot* lookup(const std::string& id);  // mutex held; nullptr for a robot the site does not have
  const Robot* lookup(const std::string& id) const;
  Robot& find(const std::string& id);  // mutex held; throws std::invalid_argument
  const Robot& find(const std::string& id) const;
  bool addPose(Robot& r, double stamp_s, Vec2 position_m, double arrived_s);  // mutex held

  // The site's floor and walls (the floor's edges included) and its staleness limit: fixed for
  // the site's life (a goal change moves no wall).
  inference::Region floor_;
  std::vector<motion::WallSegment> walls_;
  double stale_after_s_;
  FleetParams params_;
  mutable std::mutex mutex_;
  std::vector<Robot> robots_;  // site order
  bool external_driven_ = true;
  double latest_s_ = 0.0;  // the latest site time seen (a tick or a pose), s
  std::uint64_t poses_out_of_order_ = 0;
};

}  // namespace intent::server
