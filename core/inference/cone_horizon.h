#pragma once
// A time horizon per velocity obstacle, for the counterfactual walker: people react to a
// collision a few seconds away, not to one that would happen in a minute. For each goal, a
// neighbour is an obstacle only when the walker's straight walk toward that goal (at its
// preferred speed, the neighbour keeping its velocity) would touch it within horizon_s; the
// HRVO decision for the goal is then taken among those neighbours only.
//
// This truncates each cone where it matters most exactly: when the straight walk meets nobody
// within the horizon, the answer is the straight walk, as with truncated obstacles. When it
// does, the neighbours it meets are avoided with their full cones, and the others are ignored
// (a truncated-cone search would keep their near parts too). Goals with the same set of
// obstacles share one decideForGoals call, so the answer for a goal is bitwise that of deciding
// it alone among its obstacles.

#include <cstdint>
#include <span>
#include <vector>

#include "motion/hrvo_decision.h"

namespace intent::inference {

// Seconds until a disc at p_self moving at v_self comes within `reach` of p_other moving at
// v_other (0 when already within it); +infinity when it never does.
double timeToContact(Vec2 p_self, Vec2 v_self, Vec2 p_other, Vec2 v_other, double reach);

struct HorizonScratch {
  std::vector<std::uint64_t> masks;
  std::vector<std::uint32_t> order;
  std::vector<Vec2> goals;
  std::vector<motion::Decision> decisions;
  std::vector<motion::AgentState> agents;
  std::vector<Vec2> preferred, positions;
};

// local[0] is the walker, local[1..] its candidate neighbours (their velocities in
// local_preferred); out[g] the decision for goals[g]. Neighbours past the 64th are always
// obstacles.
void decideWithinHorizon(std::span<const motion::AgentState> local, std::span<const Vec2> local_preferred,
                         std::span<const Vec2> goals, double dt_s, double horizon_s, std::span<motion::Decision> out,
                         motion::DecisionScratch& decision, HorizonScratch& scratch);

}  // namespace intent::inference
