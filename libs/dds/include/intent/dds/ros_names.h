#pragma once
// Which robot names can become DDS topics: a robot NAME is on rt/NAME/cmd_vel and
// rt/NAME/amcl_pose, and both DDS and ROS 2 allow only letters, digits and underscores in a
// name, starting with a letter ("youbot-1" makes Cyclone refuse the topic at start).

#include <cctype>
#include <string_view>

namespace intent::dds {

// The rule, as the refusals state it.
inline constexpr const char* kRosNameRule = "1..64 letters, digits and underscores, starting with a letter";

inline bool isRosName(std::string_view name) {
  if (name.empty() || name.size() > 64 || !std::isalpha(static_cast<unsigned char>(name.front()))) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

}  // namespace intent::dds
