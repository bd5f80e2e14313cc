#include "robots/robot_fleet.h"

#include <stdexcept>

namespace intent::server {

RobotFleet::RobotFleet(const SiteConfig& site, FleetParams params)
    : floor_(site.floor), walls_(site.walls), stale_after_s_(site.params.camera_stale_after_s), params_(params) {
  for (const auto& c : site.robots) robots_.emplace_back(c, params_.velocity);
}

const RobotFleet::Robot* RobotFleet::lookup(const std::string& id) const {
  for (const auto& r : robots_)
    if (r.config.id == id) return &r;
  return nullptr;
}

RobotFleet::Robot* RobotFleet::lookup(const std::string& id) {
  return const_cast<Robot*>(static_cast<const RobotFleet*>(this)->lookup(id));
}

const RobotFleet::Robot& RobotFleet::find(const std::string& id) const {
  if (const Robot* r = lookup(id)) return *r;
  throw std::invalid_argument("the site has no robot '" + id + "'");
}

RobotFleet::Robot& RobotFleet::find(const std::string& id) {
  return const_cast<Robot&>(static_cast<const RobotFleet*>(this)->find(id));
}

bool RobotFleet::fresh(const Robot& r, double now_s) const {
  return r.arrived_s && now_s - *r.arrived_s <= stale_after_s_;
}

planning::RobotLimits RobotFleet::limits(const Robot& r) const {
  planning::RobotLimits limits;
  limits.radius_m = r.config.radius_m;
  limits.max_speed_mps = r.config.speed_mps;
  limits.preferred_speed_mps = r.config.speed_mps;
  limits.max_acceleration_mps2 = params_.max_acceleration_mps2;
  return limits;
}

bool RobotFleet::observePose(const std::string& id, Vec2 position_m, double arrived_s,
                             std::optional<double> source_stamp_s) {
  std::lock_guard lock(mutex_);
  return addPose(find(id), source_stamp_s.value_or(arrived_s), position_m, arrived_s);
}

bool RobotFleet::addPose(Robot& r, double stamp_s, Vec2 position_m, double arrived_s) {
  if (!r.poses.add(stamp_s, position_m)) {
    ++poses_out_of_order_;
    return false;
  }
  r.arrived_s = arrived_s;
  if (arrived_s > latest_s_) latest_s_ = arrived_s;
  return true;
}

std::optional<Vec2> RobotFleet::position(const std::string& id) const {
  std::lock_guard lock(mutex_);
  return find(id).poses.position();
}

bool RobotFleet::observeSimulated(const std::string& id, Vec2 position_m, Vec2 velocity_mps, double stamp_s) {
  std::lock_guard lock(mutex_);
  Robot& r = find(id);
  if (!addPose(r, stamp_s, position_m, stamp_s)) return false;
  r.known_velocity = velocity_mps;
  return true;
}

Vec2 RobotFleet::velocityOf(const Robot& r) { return r.known_velocity ? *r.known_velocity : r.poses.velocity(); }

Vec2 RobotFleet::velocity(const std::string& id) const {
  std::lock_guard lock(mutex_);
  return velocityOf(find(id));
}

void RobotFleet::steerTo(const std::string& id, Vec2 goal_m) {
  std::lock_guard lock(mutex_);
  Robot& r = find(id);
  r.plan = planning::GoalPlan::single(goal_m);
  r.steered = true;
}

bool RobotFleet::setPlan(const std::string& id, planning::GoalPlan plan) {
  std::lock_guard lock(mutex_);
  Robot* r = lookup(id);
  if (!r || r->config.source != "dds") return false;  // a simulated robot walks the demo world's goals
  r->plan = std::move(plan);
  return true;
}

std::optional<planning::GoalPlan> RobotFleet::planOf(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const Robot* r = lookup(id);
  return r ? std::optional<planning::GoalPlan>(r->plan) : std::nullopt;
}

void RobotFleet::setExternalDriven(bool driven) {
  std::lock_guard lock(mutex_);
  external_driven_ = driven;
}

void RobotFleet::noteStopped(const std::string& id) {
  std::lock_guard lock(mutex_);
  find(id).command = {};
}

std::vector<RobotCommand> RobotFleet::commandAll(const FleetTick& tick) {
  std::lock_guard lock(mutex_);
  if (tick.stamp_s > latest_s_) latest_s_ = tick.stamp_s;
  std::vector<RobotCommand> out;
  for (auto& r : robots_) {
    const bool is_fresh = fresh(r, tick.stamp_s);
    const auto position = r.poses.position();
    if (is_fresh) {
      r.floor = planning::checkFloor(*position, r.config.radius_m, floor_, walls_);
      r.floor_known = true;
    }
    if (r.config.source == "dds" && !external_driven_) continue;  // the driver moves its plans on
    if (is_fresh && !r.steered) r.plan.advance(*position, limits(r).goal_radius_m + params_.goal_reach_margin_m);
    r.command = is_fresh && r.plan.current() ? commandOne(r, tick) : Vec2{};
    out.push_back({r.config.id, r.config.source, tick.stamp_s, position, r.command,
                   r.steered ? "cycle" : r.plan.kindName(), r.plan.current()});
  }
  return out;
}

Vec2 RobotFleet::commandOne(Robot& r, const FleetTick& tick) {
  const planning::RobotLimits lim = limits(r);
  const Vec2 position = *r.poses.position();
  std::vector<planning::PlannedAgent> others;
  for (const auto& person : tick.people) {
    // Its own track (the cameras see the robot too) is not an obstacle to it.
    if (norm(person.position - position) <= lim.radius_m + params_.own_track_margin_m) continue;
    others.push_back(person);
  }
  for (const auto& other : robots_)
    if (&other != &r && fresh(other, tick.stamp_s))
      others.push_back({*other.poses.position(), velocityOf(other), {}, other.config.radius_m});
  planning::PlannerParams pp;
  pp.dt_s = tick.dt_s;
  pp.prediction_step_s = tick.prediction_step_s;
  // On or beyond the floor's edge, or inside a wall's clearance: steered back, never further out.
  const auto cmd = planning::planOnFloor({position, velocityOf(r)}, *r.plan.current(), others, floor_, walls_, lim, pp);
  r.floor = cmd.check;
  r.floor_known = true;
  return cmd.command.velocity;
}

FleetRobotView RobotFleet::view(const Robot& r) {
  return {r.config.id, r.config.source, *r.poses.position(), velocityOf(r), r.config.radius_m};
}

std::vector<FleetRobotView> RobotFleet::freshRobots(double now_s) const {
  std::lock_guard lock(mutex_);
  std::vector<FleetRobotView> out;
  for (const auto& r : robots_)
    if (fresh(r, now_s)) out.push_back(view(r));
  return out;
}

std::vector<FleetRobotView> RobotFleet::posedRobots() const {
  std::lock_guard lock(mutex_);
  std::vector<FleetRobotView> out;
  for (const auto& r : robots_)
    if (r.poses.position()) out.push_back(view(r));
  return out;
}

bool RobotFleet::onRobot(Vec2 position_m, double now_s, const std::string& source) const {
  std::lock_guard lock(mutex_);
  for (const auto& r : robots_)
    if ((source.empty() || r.config.source == source) && fresh(r, now_s) &&
        norm(position_m - *r.poses.position()) <= r.config.radius_m + params_.own_track_margin_m)
      return true;
  return false;
}

std::vector<RobotStatus> RobotFleet::statuses(const std::string& source) const {
  std::lock_guard lock(mutex_);
  std::vector<RobotStatus> out;
  for (const auto& r : robots_) {
    if (r.config.source != source) continue;
    RobotStatus s;
    s.id = r.config.id;
    s.source = r.config.source;
    s.position = r.poses.position();
    s.velocity = velocityOf(r);
    s.command = r.command;
    s.plan = r.steered ? "cycle" : r.plan.kindName();
    s.goal = r.plan.current();
    if (r.arrived_s) {
      s.pose_age_s = latest_s_ - *r.arrived_s;
      s.connected = fresh(r, latest_s_);
    }
    if (r.floor_known) {
      s.floor_place = planning::floorPlaceName(r.floor.place);
      s.floor_reason = r.floor.reason;
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::uint64_t RobotFleet::posesOutOfOrder() const {
  std::lock_guard lock(mutex_);
  return poses_out_of_order_;
}

}  // namespace intent::server
