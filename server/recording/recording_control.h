#pragma once
// Starting and stopping recordings while intentd runs (--record at start, POST /v1/recordings
// later) and listing them (GET /v1/recordings). Recordings requested over HTTP go into one
// directory under a checked name, never to a path the client chose.

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "intent/observability/log.h"
#include "pipeline/tick_inputs.h"
#include "recording/recorder.h"
#include "robots/robot_command.h"
#include "site/site_config.h"

namespace intent::server {

class RecordingControl {
 public:
  RecordingControl(const SiteConfig& site, observability::Log& log, std::string directory);
  ~RecordingControl();  // stops the active recording (its summary is written)

  // Throws recording::McapIoError when the file cannot be created, std::logic_error when one
  // is already running.
  void start(const std::string& path);
  // A name ([A-Za-z0-9_.-], 1..64, no leading dot) in the recordings directory; returns the path.
  std::string startNamed(const std::string& name);
  bool stop();  // false when nothing was recording
  // Pipeline thread, every tick: forwards to the active recorder, if any (lock-free).
  void onTick(const TickInputs& inputs, const SnapshotPtr& snapshot, const std::vector<CameraImage>& images = {},
              const std::vector<RobotCommand>& commands = {});
  // Any thread (the DDS bridge's): a robot command, to the active recorder if any (lock-free).
  void onCommand(const RobotCommand& command);

  const std::string& directory() const { return directory_; }
  static bool validName(const std::string& name);

  // Prometheus lines: the active recorder's queue (now and peak) and drops; nothing when none.
  void writeMetrics(std::ostream& out) const;

  // {"directory", "active": path|null, "recordings": [{"name", "bytes"}]}
  nlohmann::json list() const;

 private:
  const SiteConfig& site_;
  observability::Log& log_;
  std::string directory_;
  mutable std::mutex mutex_;  // start/stop against each other (HTTP threads), and active_path_
  std::atomic<std::shared_ptr<recording::Recorder>> active_;
  std::string active_path_;
};

}  // namespace intent::server
