#pragma once
// Everything one tracking tick takes from the outside world: each camera's frame (if it gave
// one) and the robots' poses. The pipeline is a function of its site and the sequence of these,
// which is what makes a recording replayable: feed the same sequence, get the same outputs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "tracking/detection.h"

namespace intent::server {

struct CameraInput {
  bool has_frame = false;                // the camera gave a frame (maybe empty) this tick
  std::optional<double> source_stamp_s;  // the frame's stamp as the source gave it
  std::vector<tracking::Detection> detections;
};

struct RobotInput {
  std::size_t body = 0;  // the robot's index among the site's bodies (its inference id offset)
  std::string id;        // API id, e.g. "youbot-1"
  Vec2 position, velocity;  // m, m/s
};

struct TickInputs {
  std::uint64_t tick = 0;  // tracking ticks since start, from 1
  double stamp_s = 0.0;    // site time, s
  std::vector<CameraInput> cameras;  // one per site camera, in site order
  std::vector<RobotInput> robots;
};

}  // namespace intent::server
