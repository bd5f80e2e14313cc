#include "planning/goal_plan.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace intent::planning {

GoalPlan GoalPlan::cycle(std::vector<Vec2> goals) {
  if (goals.empty()) throw std::invalid_argument("a goal cycle needs at least one goal");
  return GoalPlan(Kind::kCycle, std::move(goals));
}

GoalPlan GoalPlan::restored(Kind kind, std::vector<Vec2> goals, std::size_t index) {
  const bool fits = (kind == Kind::kStop && goals.empty() && index == 0) ||
                    (kind == Kind::kSingle && goals.size() == 1 && index == 0) ||
                    (kind == Kind::kCycle && !goals.empty() && index < goals.size());
  if (!fits) throw std::invalid_argument("not a goal plan: kind, goals and index disagree");
  GoalPlan plan(kind, std::move(goals));
  plan.index_ = index;
  return plan;
}

const char* GoalPlan::kindName() const {
  switch (kind_) {
    case Kind::kStop:
      return "stop";
    case Kind::kSingle:
      return "single";
    case Kind::kCycle:
      return "cycle";
  }
  return "stop";
}

std::optional<Vec2> GoalPlan::current() const {
  if (kind_ == Kind::kStop || goals_.empty()) return std::nullopt;
  return goals_[index_];
}

void GoalPlan::advance(Vec2 position, double reach_radius_m) {
  if (kind_ != Kind::kCycle) return;
  if (norm(goals_[index_] - position) <= reach_radius_m) index_ = (index_ + 1) % goals_.size();
}

std::vector<std::size_t> clockwiseOrder(std::span<const Vec2> points) {
  if (points.empty()) return {};
  Vec2 centre{};
  for (const Vec2& p : points) centre = centre + p;
  centre = centre / static_cast<double>(points.size());
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  const auto angle = [&](std::size_t i) { return std::atan2(points[i].y - centre.y, points[i].x - centre.x); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return angle(a) > angle(b); });
  return order;
}

std::vector<Vec2> clockwiseTour(std::span<const Vec2> points, Vec2 from) {
  if (points.empty()) return {};
  const std::vector<std::size_t> order = clockwiseOrder(points);
  std::size_t start = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (normSq(points[order[k]] - from) < normSq(points[order[start]] - from)) start = k;
  std::vector<Vec2> tour;
  for (std::size_t k = 0; k < order.size(); ++k) tour.push_back(points[order[(start + k) % order.size()]]);
  return tour;
}

}  // namespace intent::planning
