#include "inference/cone_horizon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "motion/preferred_velocity.h"
#include "motion/world_view.h"

namespace intent::inference {

double timeToContact(Vec2 p_self, Vec2 v_self, Vec2 p_other, Vec2 v_other, double reach) {
  const Vec2 p = p_other - p_self;  // where the other is, relative to the walker
  const Vec2 w = v_self - v_other;  // how fast the walker closes on it
  const double c = normSq(p) - reach * reach;
  if (c <= 0.0) return 0.0;
  const double b = dot(p, w), a = normSq(w);
  // |p - w t| = reach: a t² - 2 b t + c = 0; a first contact needs b > 0 and a real root.
  const double discriminant = b * b - a * c;
  if (b <= 0.0 || discriminant < 0.0) return std::numeric_limits<double>::infinity();
  return (b - std::sqrt(discriminant)) / a;
}

void decideWithinHorizon(std::span<const motion::AgentState> local, std::span<const Vec2> local_preferred,
                         std::span<const Vec2> goals, double dt_s, double horizon_s, std::span<motion::Decision> out,
                         motion::DecisionScratch& decision, HorizonScratch& s) {
  const motion::AgentState& self = local[0];
  const std::size_t neighbours = local.size() - 1;
  s.masks.assign(goals.size(), 0);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Vec2 walk = motion::preferredVelocity(self.position, goals[g], self.params.preferred_speed_mps, dt_s);
    for (std::size_t i = 0; i < std::min<std::size_t>(neighbours, 64); ++i) {
      const motion::AgentState& other = local[i + 1];
      const double reach = self.params.radius_m + other.params.radius_m;
      if (timeToContact(self.position, walk, other.position, local_preferred[i + 1], reach) < horizon_s)
        s.masks[g] |= std::uint64_t{1} << i;
    }
  }
  s.order.resize(goals.size());
  for (std::uint32_t g = 0; g < goals.size(); ++g) s.order[g] = g;
  std::sort(s.order.begin(), s.order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return s.masks[a] != s.masks[b] ? s.masks[a] < s.masks[b] : a < b;
  });
  for (std::size_t begin = 0; begin < s.order.size();) {
    const std::uint64_t mask = s.masks[s.order[begin]];
    std::size_t end = begin;
    while (end < s.order.size() && s.masks[s.order[end]] == mask) ++end;
    s.agents.assign(1, self);
    s.preferred.assign(1, local_preferred[0]);
    for (std::size_t i = 0; i < neighbours; ++i)
      if (i >= 64 || (mask >> i) & 1u) {
        s.agents.push_back(local[i + 1]);
        s.preferred.push_back(local_preferred[i + 1]);
      }
    s.goals.clear();
    for (std::size_t k = begin; k < end; ++k) s.goals.push_back(goals[s.order[k]]);
    s.decisions.resize(s.goals.size());
    motion::positionsOf(s.agents, s.positions);
    const motion::KdTree tree(s.positions);
    const motion::WorldView world{s.agents, s.preferred, {}, &tree, dt_s};
    motion::decideForGoals(world, 0, s.goals, s.decisions, decision);
    for (std::size_t k = begin; k < end; ++k) out[s.order[k]] = s.decisions[k - begin];
    begin = end;
  }
}

}  // namespace intent::inference
