#pragma once
// Records a running pipeline to MCAP (--record FILE): every tick's inputs, every snapshot, and
// the Foxglove channels. The pipeline thread only queues (inputs, snapshot) pairs; encoding,
// compression and file writes happen on the recorder's own thread, so a slow or full disk never
// holds the pipeline up. A write error (ENOSPC, EIO) stops the recording with an error in the
// log; the pipeline and the API carry on. When the queue is full, ticks are dropped and counted.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/log.h"
#include "pipeline/frames_camera.h"
#include "pipeline/snapshot.h"
#include "pipeline/tick_inputs.h"
#include "recording/mcap_writer.h"
#include "site/site_config.h"

namespace intent::recording {

struct RecorderParams {
  std::string path;
  McapWriterParams mcap{};
  std::size_t max_queued_ticks = 3000;  // about 100 s at 30 Hz before ticks are dropped
};

class Recorder {
 public:
  // Opens the file (throws McapIoError when it cannot be created); writing starts on the
  // recorder thread.
  Recorder(RecorderParams params, const server::SiteConfig& site, server::Log& log);
  ~Recorder();  // stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Pipeline thread, after every tick; snapshot is null on ticks without inference; images are
  // the frames cameras' JPEGs read this tick (shared, not copied). Never blocks on I/O and never
  // throws.
  void onTick(const server::TickInputs& inputs, const server::SnapshotPtr& snapshot,
              const std::vector<server::CameraImage>& images = {});
  // Drains the queue, writes the summary and closes the file; idempotent.
  void stop();

  bool failed() const;
  std::uint64_t dropped() const;

 private:
  struct Item {
    server::TickInputs inputs;
    server::SnapshotPtr snapshot;
    std::vector<server::CameraImage> images;
  };
  void run();
  void open();
  void write(const Item& item);

  RecorderParams params_;
  const server::SiteConfig& site_;
  server::Log& log_;
  std::vector<std::string> camera_ids_;
  McapWriter writer_;
  std::map<std::string, std::uint16_t> channel_;  // topic -> channel id
  std::vector<std::string> last_agents_;           // for appeared / left events

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  bool stopping_ = false, failed_ = false;
  std::uint64_t dropped_ = 0;
  std::thread thread_;
};

}  // namespace intent::recording
