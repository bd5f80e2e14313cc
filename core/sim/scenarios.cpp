#include "sim/scenarios.h"

#include <cmath>
#include <numbers>

namespace intent::sim {

using motion::AgentParams;
using motion::AgentState;
using motion::HrvoSimulator;

std::optional<Scenario> parseScenario(std::string_view name) {
  if (name == "swap") return Scenario::kSwap;
  if (name == "circle") return Scenario::kCircle;
  if (name == "lattice") return Scenario::kLattice;
  return std::nullopt;
}

std::string_view scenarioName(Scenario scenario) {
  switch (scenario) {
    case Scenario::kSwap:
      return "swap";
    case Scenario::kCircle:
      return "circle";
    case Scenario::kLattice:
      return "lattice";
  }
  return "?";
}

AgentParams referenceAgentParams() {
  AgentParams p;
  p.radius_m = 1.5;
  p.preferred_speed_mps = 1.0;
  p.max_speed_mps = 2.0;
  p.max_acceleration_mps2 = motion::kUnlimited;
  p.goal_radius_m = 1.5;
  p.neighbour_distance_m = 15.0;
  p.max_neighbours = 10;
  p.uncertainty_offset_mps = 0.0;
  return p;
}

HrvoSimulator makeCircle(std::size_t agents) {
  HrvoSimulator sim({kReferenceTimeStep_s});
  const double arc_m = 5.0;
  const double radius = static_cast<double>(agents) * arc_m / (2.0 * std::numbers::pi);
  for (std::size_t i = 0; i < agents; ++i) {
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(agents);
    const Vec2 p{radius * std::cos(angle), radius * std::sin(angle)};
    sim.addAgent(AgentState{p, {}, -p, referenceAgentParams()});
  }
  return sim;
}

HrvoSimulator makeSwap(double lateral_offset_m) {
  HrvoSimulator sim({kReferenceTimeStep_s});
  const Vec2 a{-10.0, 0.0};
  const Vec2 b{10.0, lateral_offset_m};
  sim.addAgent(AgentState{a, {}, b, referenceAgentParams()});
  sim.addAgent(AgentState{b, {}, a, referenceAgentParams()});
  return sim;
}

HrvoSimulator makeLattice(std::size_t agents) {
  HrvoSimulator sim({kReferenceTimeStep_s});
  const double spacing_m = 4.0;
  const auto per_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(agents))));
  const std::size_t rows = per_row == 0 ? 0 : (agents + per_row - 1) / per_row;
  const Vec2 centre{0.5 * spacing_m * static_cast<double>(per_row - 1),
                    0.5 * spacing_m * static_cast<double>(rows - 1)};
  for (std::size_t i = 0; i < agents; ++i) {
    const Vec2 p =
        Vec2{spacing_m * static_cast<double>(i % per_row), spacing_m * static_cast<double>(i / per_row)} - centre;
    sim.addAgent(AgentState{p, {}, -p, referenceAgentParams()});
  }
  return sim;
}

HrvoSimulator makeScenario(Scenario scenario, std::size_t agents) {
  switch (scenario) {
    case Scenario::kSwap:
      return makeSwap();
    case Scenario::kCircle:
      return makeCircle(agents);
    case Scenario::kLattice:
      return makeLattice(agents);
  }
  return makeCircle(agents);
}

}  // namespace intent::sim
