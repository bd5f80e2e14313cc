#pragma once
// A tick as the messages of the session's channels (session_channels.h): what the recorder
// writes to a file and the Foxglove WebSocket server sends live, encoded by one function so
// the two cannot drift. Not thread-safe: one encoder per consumer, fed ticks in order (it
// remembers the agents of the last snapshot for the "appeared" / "left" log lines).

#include <string>
#include <vector>

#include "cameras/frames_camera.h"
#include "pipeline/tick_inputs.h"
#include "recording/foxglove_messages.h"
#include "robots/robot_command.h"
#include "site/site_config.h"
#include "snapshot/snapshot.h"

namespace intent::recording {

class SessionEncoder {
 public:
  explicit SessionEncoder(const server::SiteConfig& site);

  // /intent/site: the site document as loaded.
  EncodedMessage site() const;
  // A robot command: /intent/commands and its /robots/commands arrow.
  std::vector<EncodedMessage> command(const server::RobotCommand& command) const;
  // One tick, in the recorder's order: its commands, its inputs (when given: a plain replay has
  // none), the frames cameras' images and calibrations, and with a snapshot the snapshot, the
  // Foxglove channels and the log lines for agents that appeared or left since the last one.
  std::vector<EncodedMessage> tick(const server::TickInputs* inputs, const server::Snapshot* snapshot,
                                   const std::vector<server::CameraImage>& images,
                                   const std::vector<server::RobotCommand>& commands);

 private:
  const server::SiteConfig& site_;
  std::vector<std::string> camera_ids_;
  std::vector<std::string> last_agents_;  // sorted
};

}  // namespace intent::recording
