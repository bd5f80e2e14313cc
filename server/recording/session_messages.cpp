#include "recording/session_messages.h"

#include <algorithm>
#include <iterator>

#include "recording/camera_messages.h"
#include "recording/session_record.h"

namespace intent::recording {

SessionEncoder::SessionEncoder(const server::SiteConfig& site) : site_(site) {
  for (const auto& c : site_.cameras) camera_ids_.push_back(c.id);
}

EncodedMessage SessionEncoder::site() const { return {kSiteTopic, site_.document.dump()}; }

std::vector<EncodedMessage> SessionEncoder::command(const server::RobotCommand& command) const {
  return {{kCommandsTopic, commandJson(command).dump()}, foxgloveCommandArrow(command)};
}

std::vector<EncodedMessage> SessionEncoder::tick(const server::TickInputs* inputs, const server::Snapshot* snapshot,
                                                 const std::vector<server::CameraImage>& images,
                                                 const std::vector<server::RobotCommand>& commands) {
  std::vector<EncodedMessage> out;
  for (const auto& c : commands)
    for (auto& m : command(c)) out.push_back(std::move(m));
  if (inputs) out.push_back({kInputsTopic, inputsJson(*inputs, camera_ids_).dump()});
  for (const auto& image : images) {
    const auto& camera = site_.cameras.at(image.camera);
    // The calibration goes with every image: a reader joining anywhere (or seeking) has it.
    // Only a frames camera gives images.
    for (auto& m : cameraMessages(image, camera.id, camera.as<server::FramesCameraConfig>()->tsai))
      out.push_back(std::move(m));
  }
  if (!snapshot) return out;
  const auto& s = *snapshot;
  out.push_back({kSnapshotTopic, snapshotRecordJson(s).dump()});
  for (auto& m : foxgloveMessages(s, site_)) out.push_back(std::move(m));

  std::vector<std::string> now;
  for (const auto& a : s.agents) now.push_back(a.id);
  std::sort(now.begin(), now.end());
  std::vector<std::string> came, went;
  std::set_difference(now.begin(), now.end(), last_agents_.begin(), last_agents_.end(), std::back_inserter(came));
  std::set_difference(last_agents_.begin(), last_agents_.end(), now.begin(), now.end(), std::back_inserter(went));
  for (const auto& id : came) out.push_back(foxgloveLog(s.stamp_s, LogLevel::kInfo, "agent " + id + " appeared"));
  for (const auto& id : went) out.push_back(foxgloveLog(s.stamp_s, LogLevel::kInfo, "agent " + id + " left"));
  last_agents_ = std::move(now);
  return out;
}

}  // namespace intent::recording
