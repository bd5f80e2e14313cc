#pragma once
// Which DDS partition a camera's beliefs travel in: "intent/camera/<id>", one per camera. With
// DDS Security, a camera's permissions (scripts/site-pki.sh) allow it to publish intent/beliefs
// in its own partition only, and intentd reads each camera through a reader on that camera's
// partition and refuses a belief that names another camera (intent_dds_beliefs_rejected_total
// {reason="camera_mismatch"}). So one camera's identity cannot feed fusion as another camera.
// Cyclone checks the permissions on both sides: when a writer is created, and when a remote
// writer is matched (its signed permissions, not its word).
//
// A partition name is a pattern in DDS ('*', '?', '[' match), and a camera's enclave is a
// directory named after it: a "dds" camera's id is therefore plain (isBeliefCameraId).

#include <cctype>
#include <string>
#include <string_view>

namespace intent::dds {

inline constexpr std::string_view kBeliefPartitionPrefix = "intent/camera/";
// What a reader of every camera's beliefs uses (a pattern).
inline constexpr const char* kAllBeliefPartitions = "intent/camera/*";

inline constexpr const char* kBeliefCameraIdRule =
    "1..64 letters, digits, '_', '-' and '.', starting with a letter or digit";

inline bool isBeliefCameraId(std::string_view id) {
  if (id.empty() || id.size() > 64 || !std::isalnum(static_cast<unsigned char>(id.front()))) return false;
  for (const char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

inline std::string beliefPartition(std::string_view camera_id) {
  std::string partition(kBeliefPartitionPrefix);
  partition += camera_id;
  return partition;
}

}  // namespace intent::dds
