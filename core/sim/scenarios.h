#pragma once
// The standard crowd scenarios used by intent-sim, the tests and the benchmarks.

#include <cstddef>
#include <optional>
#include <string_view>

#include "motion/hrvo_simulator.h"

namespace intent::sim {

enum class Scenario { kSwap, kCircle, kLattice };

std::optional<Scenario> parseScenario(std::string_view name);
std::string_view scenarioName(Scenario scenario);

// The reference setup of the HRVO circle example: dt 0.25 s, neighbour distance 15 m, at most
// 10 neighbours, radius 1.5 m, goal radius 1.5 m, preferred speed 1 m/s, max speed 2 m/s, no
// acceleration limit.
motion::AgentParams referenceAgentParams();
inline constexpr double kReferenceTimeStep_s = 0.25;

// N agents evenly on a circle with 5 m of arc between neighbours, each heading to its antipode.
motion::HrvoSimulator makeCircle(std::size_t agents);
// Two agents 20 m apart walking head on to each other's start; lateral_offset_m shifts the
// second one sideways to break the mirror symmetry.
motion::HrvoSimulator makeSwap(double lateral_offset_m = 0.0);
// N agents on a 4 m grid (ceil(sqrt N) per row), each heading to its point reflected through
// the centre: everyone crosses the middle at once.
motion::HrvoSimulator makeLattice(std::size_t agents);

motion::HrvoSimulator makeScenario(Scenario scenario, std::size_t agents);

}  // namespace intent::sim
