#pragma once
// Everything one tick takes from the outside world: each camera's frame (if it gave one), the
// robots' poses (on clock ticks), and what the transports and the API handed the pipeline since
// the last tick (DDS beliefs and robot poses, a new goal set). The pipeline is a function of its
// site and the sequence of these, which is what makes a recording replayable: feed the same
// sequence, get the same outputs.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec2.h"
#include "inference/goal_set.h"
#include "tracking/detection.h"
#include "tracking/messages.h"

namespace intent::server {

struct CameraInput {
  bool has_frame = false;                // the camera gave a frame (maybe empty) this tick
  std::optional<double> source_stamp_s;  // the frame's stamp as the source gave it
  std::vector<tracking::Detection> detections;
};

struct RobotInput {
  std::size_t body = 0;     // the robot's index among the site's bodies (its inference id offset)
  std::string id;           // API id, e.g. "youbot-1"
  Vec2 position, velocity;  // m, m/s
  // m/s, the velocity its planner commanded this tick (the base then reaches `velocity` under
  // its acceleration limit); nullopt in recordings from before commands were kept with poses.
  std::optional<Vec2> command;
};

// A camera node's belief (source "dds"), as Pipeline::receiveBelief took it.
struct BeliefInput {
  std::size_t camera = 0;  // index into the site's cameras
  tracking::Belief belief;
};

// An external (DDS) robot's pose, as Pipeline::setRobotPose took it.
struct RobotPoseInput {
  std::string robot;  // the site's robot id
  Vec2 position;      // m
  // m/s, measured from its poses when it was taken (for the record: a reprocess measures it
  // again from the recorded poses).
  Vec2 velocity;
  std::optional<double> source_stamp_s;  // s, the pose's own stamp (the robot's clock), if it had one
};

struct TickInputs {
  std::uint64_t tick = 0;  // ticks since start, from 1 (clock and arrival ticks alike)
  double stamp_s = 0.0;    // site time, s: k / tracking_hz on the clock, in between for an arrival
  // A tick of the periodic clock (the world steps, cameras read on site time give frames,
  // inference runs every tracking_hz / inference_hz clock ticks); false: an arrival tick, early,
  // for data that came from outside between two clock ticks.
  bool on_clock = true;
  // The tick took data that arrived from outside (posted detections, a DDS belief): it publishes
  // a snapshot even off the inference cadence.
  bool arrived = false;
  std::vector<CameraInput> cameras;  // one per site camera, in site order
  std::vector<RobotInput> robots;
  // Arrived between the previous tick and this one and applied before it (at the previous
  // tick's site time), each kind in arrival order. The kinds touch disjoint state (goal
  // inference, fusion, external robots), so their relative order does not matter.
  std::optional<std::vector<inference::Goal>> goals;  // the goal set that replaced the old one
  std::vector<BeliefInput> beliefs;
  std::vector<RobotPoseInput> robot_poses;
};

}  // namespace intent::server
