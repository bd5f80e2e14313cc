#pragma once
// One HRVO decision: the velocity agent j takes this step, given everyone's state at the stamp.
// A pure function of the WorldView (no per-agent memory, no dependence on the order agents are
// decided in), which is what makes counterfactual questions answerable: "what would j do if its
// goal were g?" is the same computation with another preferred velocity for j.
//
// Split in two so that many goals share the work that does not depend on the goal:
//   gatherNeighbourhood: neighbour search, one obstacle per neighbour and wall (both hybrid
//                        apexes precomputed);
//   chooseVelocity:      pick the apexes for j's preferred velocity, select, limit acceleration.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "motion/velocity_obstacle.h"
#include "motion/velocity_selection.h"
#include "motion/world_view.h"

namespace intent::motion {

struct Neighbourhood {
  std::vector<NeighbourObstacle> agents;  // nearest first
  std::vector<VelocityObstacle> walls;
};

// Per-thread buffers. Cleared before every use, so nothing carries over between decisions.
struct DecisionScratch {
  std::vector<NeighbourHit> hits;
  Neighbourhood neighbourhood;
  std::vector<VelocityObstacle> obstacles;
  SelectionScratch selection;
  // decideForGoals: goals grouped by which hybrid apex each neighbour takes for them.
  std::vector<Vec2> goal_preferred;
  std::vector<std::uint64_t> goal_signature;
  std::vector<std::uint32_t> goal_order;
  SharedSelection shared;
};

// Which candidate search chooseVelocity runs (velocity_selection.h). All give the same answer,
// bit for bit; they differ in speed. kExhaustive is the reference for tests and the benchmarks'
// baseline.
enum class SelectionMethod { kFast, kExhaustive };

struct Decision {
  Vec2 velocity;        // m/s, after the acceleration limit
  bool collision_free;  // false when every candidate was inside some obstacle
};

void gatherNeighbourhood(const WorldView& world, std::size_t agent, std::vector<NeighbourHit>& hits,
                         Neighbourhood& out);

// The chosen velocity with the change since the last step shortened to max_acceleration * dt.
Decision limitAcceleration(const AgentState& self, const SelectionResult& chosen, double dt_s);

Decision chooseVelocity(const AgentState& self, const Neighbourhood& neighbourhood, Vec2 preferred_velocity,
                        double dt_s, DecisionScratch& scratch, SelectionMethod method = SelectionMethod::kFast);

// The decision for agent `agent` with its preferred velocity from the view.
Decision decide(const WorldView& world, std::size_t agent, DecisionScratch& scratch,
                SelectionMethod method = SelectionMethod::kFast);

// The counterfactual query: for each goals[g], the velocity `agent` would take this step if that
// were its goal, everyone else as in the view. out.size() must equal goals.size(). Goals for
// which every neighbour's obstacle takes the same hybrid apex share one set of obstacles and
// one SharedSelection; the answers are bitwise those of deciding each goal alone.
void decideForGoals(const WorldView& world, std::size_t agent, std::span<const Vec2> goals, std::span<Decision> out,
                    DecisionScratch& scratch, SelectionMethod method = SelectionMethod::kFast);

}  // namespace intent::motion
