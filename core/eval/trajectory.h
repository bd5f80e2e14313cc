#pragma once
// Observed positions of people over time, the input of offline evaluations.

#include <cstdint>
#include <vector>

#include "geometry/vec2.h"

namespace intent::eval {

struct TrajectorySample {
  double t_s;
  std::uint64_t id;
  Vec2 position;  // m
};

}  // namespace intent::eval
