#pragma once
// Choosing a velocity outside a set of velocity obstacles, as close as possible to the
// preferred velocity (HRVO's ClearPath-style candidate search).
//
// Candidates, each tagged with the obstacles whose boundary it lies on:
//   (a) the preferred velocity, shortened to max speed;
//   (b) its projection on every leg ray, when strictly inside the max-speed disc;
//   (c) every point where a leg ray crosses the max-speed circle;
//   (d) every crossing of two leg rays strictly inside the disc (an obstacle's own two legs
//       cross at its apex).
// A candidate is valid when it is inside no obstacle other than its own. The result is the valid
// candidate nearest the preferred velocity, ties broken by a fixed candidate key, so the answer
// never depends on the order obstacles arrive in beyond their index. When no candidate is valid
// (the agent is boxed in), the fallback is the candidate whose deepest penetration into any
// obstacle is smallest: the least bad violation, not an arbitrary one.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "motion/velocity_obstacle.h"

namespace intent::motion {

struct VelocityCandidate {
  Vec2 velocity;
  std::uint32_t obstacle_a;  // obstacles it lies on, kNoObstacle when none
  std::uint32_t obstacle_b;
  std::uint64_t key;  // total order among candidates at equal distance
};
inline constexpr std::uint32_t kNoObstacle = 0xffffffffu;

// Reusable buffers, one per thread, so the per-step hot path never allocates.
struct SelectionScratch {
  // Legs as structure of arrays, so that the crossing loop vectorises.
  struct Legs {
    std::vector<double> apex_x, apex_y, dir_x, dir_y;
    std::vector<double> bound_sq;  // squared distance from the preferred velocity to the line
    void resize(std::size_t n) {
      for (auto* v : {&apex_x, &apex_y, &dir_x, &dir_y, &bound_sq}) v->resize(n);
    }
  };
  // One row of leg crossings: the point, and its squared distance (infinity: no candidate).
  struct Row {
    std::vector<double> x, y, distance_sq;
    void resize(std::size_t n) {
      for (auto* v : {&x, &y, &distance_sq}) v->resize(n);
    }
  };
  Legs legs;
  Row row;
  struct Ranked {
    double distance_sq;
    std::uint64_t key;
    std::uint32_t slot;  // in candidates
  };
  std::vector<VelocityCandidate> candidates;  // every candidate, for the exhaustive search
  std::vector<Ranked> order;
};

struct SelectionResult {
  Vec2 velocity;
  bool valid;  // false: no collision-free candidate existed, velocity is the fallback
};

// The selection. Every candidate is considered, but one whose leg's line is already farther
// than the best valid candidate found is skipped unbuilt, and only candidates nearer than that
// best are tested for validity. Nothing is stored; same answer as selectVelocityExhaustive,
// bit for bit.
SelectionResult selectVelocity(std::span<const VelocityObstacle> obstacles, Vec2 preferred, double max_speed_mps,
                               SelectionScratch& scratch);

// Reference, as public HRVO implementations choose: store every candidate, sort by distance,
// test in that order. Kept for tests and as the benchmarks' baseline.
SelectionResult selectVelocityExhaustive(std::span<const VelocityObstacle> obstacles, Vec2 preferred,
                                         double max_speed_mps, SelectionScratch& scratch);

// The selection for many preferred velocities against one set of obstacles (one agent, many
// goals). Candidates (c) and (d), and whether they are valid, do not depend on the preferred
// velocity: prepare() builds them once and keeps the valid ones; select() then only has to test
// the preferred velocity and its projections. Bitwise the answer of selectVelocity. The
// obstacles must stay alive and unchanged between prepare() and the last select().
class SharedSelection {
 public:
  void prepare(std::span<const VelocityObstacle> obstacles, double max_speed_mps);
  SelectionResult select(Vec2 preferred);

 private:
  std::span<const VelocityObstacle> obstacles_;
  double max_speed_mps_ = 0.0;
  std::vector<VelocityCandidate> fixed_;  // the valid circle crossings, leg crossings, apexes
  std::vector<VelocityCandidate> all_;    // the fallback's full candidate list
  SelectionScratch scratch_;
};

// All candidates (a)-(d), in key order of generation. Exposed for tests.
void enumerateCandidates(std::span<const VelocityObstacle> obstacles, Vec2 preferred, double max_speed_mps,
                         std::vector<VelocityCandidate>& out);

}  // namespace intent::motion
