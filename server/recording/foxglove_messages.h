#pragma once
// A snapshot as Foxglove Protobuf messages (foxglove.* from @foxglove/schemas), the channels
// Rerun and Foxglove render. Protobuf stays behind this interface: callers see topic names,
// schema names, descriptor sets and serialised bytes.
//
//   /tf              foxglove.FrameTransform  tf#/ -> world, identity (Rerun's 3D view needs a root)
//   /agents/people   foxglove.PosesInFrame    tracked people, heading along their velocity
//   /agents/robots   foxglove.PosesInFrame    robots
//   /agents/points   foxglove.PointCloud      every agent (x, y, z, p = most likely goal's probability)
//   /scene           foxglove.SceneUpdate     floor, walls, goals, camera footprints, predicted paths
//   /log             foxglove.Log             events (recording started, agents appearing and leaving)
//   /robots/commands foxglove.SceneUpdate     each robot's last command as an arrow from the robot

#include <string>
#include <vector>

#include "robots/robot_command.h"
#include "site/site_config.h"
#include "snapshot/snapshot.h"

namespace google::protobuf {
class Descriptor;
}

namespace intent::recording {

struct FoxgloveTopic {
  std::string topic;
  std::string schema;  // full Protobuf name, e.g. "foxglove.FrameTransform"
};

struct EncodedMessage {
  std::string topic;
  std::string data;  // serialised Protobuf
};

enum class LogLevel { kInfo = 2, kWarning = 3, kError = 4 };  // foxglove.Log.Level values

inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kRootFrame = "tf#/";

std::vector<FoxgloveTopic> foxgloveTopics();
// A serialised google.protobuf.FileDescriptorSet of the message and everything it imports: the
// schema data MCAP's "protobuf" encoding asks for. Throws std::invalid_argument for an unknown name.
std::string foxgloveDescriptorSet(const std::string& schema);
// The same for any compiled message type (camera_messages uses it for its own two).
std::string descriptorSetOf(const google::protobuf::Descriptor& message);
std::vector<EncodedMessage> foxgloveMessages(const server::Snapshot& s, const server::SiteConfig& site);
EncodedMessage foxgloveLog(double stamp_s, LogLevel level, const std::string& message);
// An arrow from the robot along the commanded velocity, as long as the robot would go in one
// second, replacing the robot's previous one; it fades after a second without a new command.
// No arrow (an empty entity) for a stop or a robot without a pose.
EncodedMessage foxgloveCommandArrow(const server::RobotCommand& command);

}  // namespace intent::recording
