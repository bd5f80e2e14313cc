#pragma once
// intentd --replay FILE [--reprocess] [--speed X]: a recorded session served through the same
// runner, API and stream as a live one.
//   replay     the recorded snapshots, as they were published (the pipeline does not run)
//   reprocess  the recorded inputs fed through a fresh pipeline built from the recorded site:
//              deterministic, so the same recording and parameters give the same outputs
// Speed is site time per wall time; 0 goes as fast as the machine can.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "intent/observability/log.h"
#include "recording/replay_session.h"
#include "runner/pipeline_runner.h"
#include "site/site_config.h"

namespace intent::server {

struct PlaybackOptions {
  std::string file;
  bool reprocess = false;
  double speed = 1.0;
  std::string data_dir = "../shared/data";  // for a recorded site's calibrations (reprocess)
};

class Playback {
 public:
  Playback(PlaybackOptions options, observability::Log& log);  // reads the file; throws on an unreadable one
  // The recorded site (with its data files when reprocessing and they are there).
  SiteConfig site() const;
  // finished runs on the pipeline thread when the last tick has been played.
  RunnerOptions runnerOptions(std::function<void()> finished);

 private:
  PlaybackOptions options_;
  observability::Log& log_;
  recording::Recording recording_;
  std::unique_ptr<recording::SnapshotReplay> replay_;
  std::size_t next_ = 0;  // reprocess: the next recorded tick
  std::optional<std::chrono::steady_clock::time_point> started_;
};

}  // namespace intent::server
