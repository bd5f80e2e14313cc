#pragma once
// Records a running pipeline to MCAP (--record FILE): every tick's inputs, every snapshot, every
// robot command, and the Foxglove channels. The pipeline thread (and the DDS bridge's, for its
// commands) only queue values; encoding, compression and file writes happen on the recorder's
// own thread, so a slow or full disk never holds either up. A write error (ENOSPC, EIO) stops
// the recording with an error in the log; the pipeline and the API carry on. When the queue is
// full, ticks (or commands) are dropped and counted.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "cameras/frames_camera.h"
#include "intent/mcap/mcap_writer.h"
#include "intent/observability/log.h"
#include "pipeline/tick_inputs.h"
#include "recording/session_messages.h"
#include "robots/robot_command.h"
#include "site/site_config.h"
#include "snapshot/snapshot.h"

namespace intent::recording {

struct RecorderParams {
  std::string path;
  McapWriterParams mcap{};
  std::size_t max_queued_ticks = 3000;      // about 100 s at 30 Hz before ticks are dropped
  std::size_t max_queued_commands = 10000;  // DDS commands: 100 s of 10 robots at 10 Hz
  // What the queue may hold in inputs (detections, beliefs, images; estimated): a flood of
  // posted detections or DDS beliefs drops ticks before it exhausts memory.
  std::size_t max_queued_bytes = std::size_t{256} << 20;
};

// What is waiting for the recorder thread now, and the most it ever held (a backlog shows up
// in the peak even when it has drained by the time /metrics is read).
struct RecorderQueueStats {
  std::size_t ticks = 0, commands = 0, bytes = 0;  // bytes: the estimate max_queued_bytes bounds
  std::size_t peak_ticks = 0, peak_bytes = 0;
};

class Recorder {
 public:
  // Opens the file (throws McapIoError when it cannot be created); writing starts on the
  // recorder thread.
  Recorder(RecorderParams params, const server::SiteConfig& site, observability::Log& log);
  ~Recorder();  // stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Pipeline thread, after every tick; snapshot is null on ticks without inference; images are
  // the frames cameras' JPEGs read this tick (shared, not copied); commands the demo world's
  // robots got this tick. Never blocks on I/O and never throws.
  void onTick(const server::TickInputs& inputs, const server::SnapshotPtr& snapshot,
              const std::vector<server::CameraImage>& images = {},
              const std::vector<server::RobotCommand>& commands = {});
  // Any thread (the DDS bridge's): a command sent to a robot. Written with the log time of the
  // latest tick queued, so that the file's log times never go back. Never blocks on I/O and
  // never throws.
  void onCommand(const server::RobotCommand& command);
  // Drains the queue, writes the summary and closes the file; idempotent.
  void stop();

  bool failed() const;
  std::uint64_t dropped() const;  // ticks
  std::uint64_t droppedCommands() const;
  RecorderQueueStats queueStats() const;

 private:
  // A tick (inputs, with its snapshot, images and commands) or one command from another thread.
  struct Item {
    std::optional<server::TickInputs> inputs;
    server::SnapshotPtr snapshot;
    std::vector<server::CameraImage> images;
    std::vector<server::RobotCommand> commands;
    std::uint64_t log_time_ns = 0;
  };
  void run();
  void open();
  void write(const Item& item);

  RecorderParams params_;
  const server::SiteConfig& site_;
  observability::Log& log_;
  McapWriter writer_;
  SessionEncoder encoder_;                        // recorder thread only
  std::map<std::string, std::uint16_t> channel_;  // topic -> channel id

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  std::size_t queued_ticks_ = 0, queued_commands_ = 0, queued_bytes_ = 0;  // in queue_
  std::size_t peak_ticks_ = 0, peak_bytes_ = 0;                            // since start
  std::uint64_t last_tick_ns_ = 0;                                         // the latest tick queued
  bool stopping_ = false, failed_ = false;
  std::uint64_t dropped_ = 0, dropped_commands_ = 0;
  std::thread thread_;
};

}  // namespace intent::recording
