#pragma once
// The robots' plans shared between the servers of a site (intent/robot_plans,
// schemas/idl/standby.idl): the driving server publishes each robot's plan when it changes (a
// REST goal, a stop, a cycle moving on), and the others take it, so that a standby that takes
// over drives every robot to the goal the primary was driving it to. Reliable and
// transient-local (dds_entity.h, kPlans): a standby started later gets the latest plan of
// each robot at once.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "intent/dds/dds_entity.h"
#include "planning/goal_plan.h"
#include "standby.h"  // idlc-generated

namespace intent::server {

class RobotPlans {
 public:
  // self: this server's name (Failover::self()); its own plans are not taken back.
  RobotPlans(const dds::Entity& participant, std::string self);

  // false when Cyclone refuses it; a plan of more than 64 goals is not publishable (false).
  bool publish(const std::string& robot, const planning::GoalPlan& plan);
  // The plans other servers published since the last call, in arrival order; a sample that does
  // not make a plan (a foreign writer's) is skipped and counted in rejected().
  void take(const std::function<void(const std::string& robot, planning::GoalPlan plan)>& apply);
  std::uint64_t rejected() const { return rejected_.load(); }  // thread-safe

 private:
  std::string self_;
  dds::Writer<intent_dds_RobotPlan> writer_;
  dds::Reader<intent_dds_RobotPlan> reader_;
  std::uint64_t seq_ = 0;
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace intent::server
