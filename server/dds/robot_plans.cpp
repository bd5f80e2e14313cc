#include "dds/robot_plans.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "intent/dds/bounded_string.h"

namespace intent::server {

namespace {

constexpr std::uint32_t kMaxGoals = 64;  // the IDL's bound

}  // namespace

RobotPlans::RobotPlans(const dds::Entity& participant, std::string self)
    : self_(std::move(self)),
      writer_(participant, &intent_dds_RobotPlan_desc, "intent/robot_plans", dds::QosKind::kPlans),
      reader_(participant, &intent_dds_RobotPlan_desc, "intent/robot_plans", dds::QosKind::kPlans) {}

bool RobotPlans::publish(const std::string& robot, const planning::GoalPlan& plan) {
  if (plan.goals().size() > kMaxGoals) return false;
  std::vector<intent_dds_PlanGoal> goals;
  for (const Vec2 g : plan.goals()) goals.push_back({g.x, g.y});
  intent_dds_RobotPlan m{};
  dds::copyBounded(m.robot, robot);
  dds::copyBounded(m.server, self_);
  m.kind = static_cast<std::uint8_t>(plan.kind());
  m.goals._maximum = m.goals._length = static_cast<std::uint32_t>(goals.size());
  m.goals._buffer = goals.data();
  m.goals._release = false;  // ours: Cyclone only reads it during the write
  m.index = static_cast<std::uint32_t>(plan.index());
  m.seq = ++seq_;
  return writer_.write(m);
}

void RobotPlans::take(const std::function<void(const std::string&, planning::GoalPlan)>& apply) {
  while (reader_.take([&](const intent_dds_RobotPlan& m, std::int64_t) {
    if (dds::fromBounded(m.server) == self_) return;
    try {
      if (m.kind > static_cast<std::uint8_t>(planning::GoalPlan::Kind::kCycle) || m.goals._length > kMaxGoals)
        throw std::invalid_argument("kind or goals out of range");
      std::vector<Vec2> goals;
      for (std::uint32_t i = 0; i < m.goals._length; ++i) {
        const Vec2 g{m.goals._buffer[i].x, m.goals._buffer[i].y};
        if (!std::isfinite(g.x) || !std::isfinite(g.y)) throw std::invalid_argument("a goal is not finite");
        goals.push_back(g);
      }
      apply(dds::fromBounded(m.robot),
            planning::GoalPlan::restored(static_cast<planning::GoalPlan::Kind>(m.kind), std::move(goals), m.index));
    } catch (const std::invalid_argument&) {
      ++rejected_;  // not a plan: counted (intent_dds_plans_rejected_total), never applied
    }
  }) > 0) {}
}

}  // namespace intent::server
