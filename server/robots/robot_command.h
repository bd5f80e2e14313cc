#pragma once
// One velocity command sent to a robot, as the recorder writes it (/intent/commands): from the
// demo world's simulated robots (pipeline thread, every tracking tick) or from the DDS bridge
// (its own thread, rt/<robot>/cmd_vel at command_hz). A plain value, copied into the recorder.

#include <optional>
#include <string>

#include "geometry/vec2.h"

namespace intent::server {

struct RobotCommand {
  std::string robot;             // the site's robot id
  std::string source;            // "simulated" (the demo world's robots) | "dds"
  double stamp_s = 0.0;          // site time of the state it was planned from, s
  std::optional<Vec2> position;  // m, where the robot was (nullopt: no pose yet)
  Vec2 velocity;                 // m/s, the commanded velocity (zero: stop)
  std::string plan = "stop";     // "stop" | "single" | "cycle"
  std::optional<Vec2> goal;      // m, where the plan heads now; nullopt when stopped
};

}  // namespace intent::server
