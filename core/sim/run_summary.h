#pragma once
// Running a simulation to the end and measuring how well the crowd behaved.

#include <cstddef>

#include "common/parallel_for.h"
#include "motion/hrvo_simulator.h"

namespace intent::sim {

struct SeparationStats {
  double min_separation_m;  // smallest centre distance between nearest neighbours
  double sum_radii_m;       // r_i + r_j of that pair
  double min_clearance_m;   // smallest (distance - r_i - r_j); < 0 means discs overlapped
};

// Over nearest-neighbour pairs of the current state (O(N log N)). Infinite for < 2 agents.
SeparationStats separation(const motion::HrvoSimulator& sim);

struct RunSummary {
  std::size_t steps = 0;
  bool all_reached = false;
  SeparationStats worst{};             // minimum over every state seen, the start included
  std::size_t boxed_in_decisions = 0;  // decisions with no collision-free candidate
};

// Steps until every agent is at its goal or max_steps have run.
RunSummary runToEnd(motion::HrvoSimulator& sim, std::size_t max_steps, ParallelFor& executor);

// A generous step budget: ten times the longest straight walk, plus 1000 steps.
std::size_t defaultStepBudget(const motion::HrvoSimulator& sim);

}  // namespace intent::sim
