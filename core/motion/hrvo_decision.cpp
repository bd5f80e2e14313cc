#include "motion/hrvo_decision.h"

#include <algorithm>
#include <cassert>

namespace intent::motion {

namespace {

AgentKinematics kinematics(const WorldView& world, std::size_t i) {
  const AgentState& a = world.agents[i];
  return {a.position, a.velocity, world.preferred_velocities[i], a.params.radius_m};
}

}  // namespace

void gatherNeighbourhood(const WorldView& world, std::size_t agent, std::vector<NeighbourHit>& hits,
                         Neighbourhood& out) {
  assert(world.index != nullptr && world.index->size() == world.agents.size());
  assert(world.preferred_velocities.size() == world.agents.size());
  const AgentState& self = world.agents[agent];
  const AgentParams& p = self.params;
  world.index->nearest(self.position, agent, p.neighbour_distance_m, p.max_neighbours, hits);

  out.agents.clear();
  const AgentKinematics me = kinematics(world, agent);
  for (const NeighbourHit& hit : hits) {
    const double tie_break = hit.index > agent ? 1.0 : -1.0;
    out.agents.push_back(
        neighbourObstacle(me, kinematics(world, hit.index), p.uncertainty_offset_mps, world.dt_s, tie_break));
  }
  out.walls.clear();
  for (const WallSegment& wall : world.walls) {
    if (distanceToWall(self.position, wall) >= p.neighbour_distance_m) continue;
    out.walls.push_back(
        wallObstacle(self.position, p.radius_m, wall, p.wall_time_horizon_s, p.uncertainty_offset_mps, world.dt_s));
  }
}

Decision limitAcceleration(const AgentState& self, const SelectionResult& chosen, double dt_s) {
  const Vec2 change = clampedLength(chosen.velocity - self.velocity, self.params.max_acceleration_mps2 * dt_s);
  return {self.velocity + change, chosen.valid};
}

Decision chooseVelocity(const AgentState& self, const Neighbourhood& neighbourhood, Vec2 preferred_velocity,
                        double dt_s, DecisionScratch& scratch, SelectionMethod method) {
  auto& obstacles = scratch.obstacles;
  obstacles.clear();
  for (const NeighbourObstacle& n : neighbourhood.agents)
    obstacles.push_back(n.forPreferredVelocity(preferred_velocity));
  obstacles.insert(obstacles.end(), neighbourhood.walls.begin(), neighbourhood.walls.end());

  const double max_speed = self.params.max_speed_mps;
  SelectionResult chosen{};
  switch (method) {
    case SelectionMethod::kFast:
      chosen = selectVelocity(obstacles, preferred_velocity, max_speed, scratch.selection);
      break;
    case SelectionMethod::kExhaustive:
      chosen = selectVelocityExhaustive(obstacles, preferred_velocity, max_speed, scratch.selection);
      break;
  }
  return limitAcceleration(self, chosen, dt_s);
}

Decision decide(const WorldView& world, std::size_t agent, DecisionScratch& scratch, SelectionMethod method) {
  gatherNeighbourhood(world, agent, scratch.hits, scratch.neighbourhood);
  return chooseVelocity(world.agents[agent], scratch.neighbourhood, world.preferred_velocities[agent], world.dt_s,
                        scratch, method);
}

void decideForGoals(const WorldView& world, std::size_t agent, std::span<const Vec2> goals, std::span<Decision> out,
                    DecisionScratch& scratch, SelectionMethod method) {
  assert(out.size() == goals.size());
  gatherNeighbourhood(world, agent, scratch.hits, scratch.neighbourhood);
  const AgentState& self = world.agents[agent];
  const auto& neighbours = scratch.neighbourhood.agents;
  auto& preferred = scratch.goal_preferred;
  preferred.resize(goals.size());
  for (std::size_t g = 0; g < goals.size(); ++g)
    preferred[g] = preferredVelocity(self.position, goals[g], self.params.preferred_speed_mps, world.dt_s);

  if (method != SelectionMethod::kFast || neighbours.size() > 64) {
    for (std::size_t g = 0; g < goals.size(); ++g)
      out[g] = chooseVelocity(self, scratch.neighbourhood, preferred[g], world.dt_s, scratch, method);
    return;
  }
  // Which apex each neighbour's obstacle takes for each goal: goals with the same pattern see
  // the same obstacles.
  auto& signature = scratch.goal_signature;
  signature.resize(goals.size());
  for (std::size_t g = 0; g < goals.size(); ++g) {
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < neighbours.size(); ++k)
      if (neighbours[k].takesCcwApex(preferred[g])) bits |= 1ull << k;
    signature[g] = bits;
  }
  auto& order = scratch.goal_order;
  order.resize(goals.size());
  for (std::uint32_t g = 0; g < order.size(); ++g) order[g] = g;
  // In place (no buffer) and deterministic: ties keep goal order through the index.
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return signature[a] < signature[b] || (signature[a] == signature[b] && a < b);
  });
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin + 1;
    while (end < order.size() && signature[order[end]] == signature[order[begin]]) ++end;
    auto& obstacles = scratch.obstacles;
    obstacles.clear();
    for (const NeighbourObstacle& n : neighbours) obstacles.push_back(n.forPreferredVelocity(preferred[order[begin]]));
    obstacles.insert(obstacles.end(), scratch.neighbourhood.walls.begin(), scratch.neighbourhood.walls.end());
    // Preparing a shared selection (every fixed candidate built and tested) costs about as
    // much as four streaming searches (measured: BM_GoalInference/100/10 and /100/100).
    constexpr std::size_t kMinSharedGroup = 4;
    if (end - begin < kMinSharedGroup) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t g = order[i];
        out[g] = limitAcceleration(
            self, selectVelocity(obstacles, preferred[g], self.params.max_speed_mps, scratch.selection), world.dt_s);
      }
    } else {
      scratch.shared.prepare(obstacles, self.params.max_speed_mps);
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t g = order[i];
        out[g] = limitAcceleration(self, scratch.shared.select(preferred[g]), world.dt_s);
      }
    }
    begin = end;
  }
}

}  // namespace intent::motion
