#include "recording/recorder.h"

#include <algorithm>
#include <cmath>

#include "recording/foxglove_messages.h"
#include "recording/session_channels.h"
#include "recording/session_record.h"

namespace intent::recording {

namespace {

std::uint64_t nanos(double s) { return static_cast<std::uint64_t>(std::llround(std::max(0.0, s) * 1e9)); }

std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// What an item keeps alive, roughly: the inputs' variable parts and the images' bytes (a
// snapshot is a few kB and shared with the API).
std::size_t approxBytes(const server::TickInputs& in, const std::vector<server::CameraImage>& images) {
  std::size_t n = sizeof(in);
  for (const auto& c : in.cameras)
    for (const auto& d : c.detections) n += sizeof(d) + d.appearance.size() * sizeof(double);
  for (const auto& b : in.beliefs)
    for (const auto& c : b.belief.components) n += sizeof(c) + c.appearance.size() * sizeof(double);
  n += in.robot_poses.size() * sizeof(server::RobotPoseInput);
  for (const auto& i : images) n += i.jpeg ? i.jpeg->size() : 0;
  return n;
}

}  // namespace

Recorder::Recorder(RecorderParams params, const server::SiteConfig& site, observability::Log& log)
    : params_(std::move(params)), site_(site), log_(log), writer_(params_.path, params_.mcap), encoder_(site_) {
  thread_ = std::thread([this] { run(); });
}

Recorder::~Recorder() { stop(); }

bool Recorder::failed() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

std::uint64_t Recorder::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

std::uint64_t Recorder::droppedCommands() const {
  std::lock_guard lock(mutex_);
  return dropped_commands_;
}

RecorderQueueStats Recorder::queueStats() const {
  std::lock_guard lock(mutex_);
  return {queued_ticks_, queued_commands_, queued_bytes_, peak_ticks_, peak_bytes_};
}

void Recorder::onTick(const server::TickInputs& inputs, const server::SnapshotPtr& snapshot,
                      const std::vector<server::CameraImage>& images,
                      const std::vector<server::RobotCommand>& commands) {
  const std::size_t size = approxBytes(inputs, images);
  Item item{inputs, snapshot, images, commands, nanos(inputs.stamp_s)};  // copied outside the lock
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || failed_) return;
    last_tick_ns_ = std::max(last_tick_ns_, item.log_time_ns);
    if (queued_ticks_ >= params_.max_queued_ticks || queued_bytes_ + size > params_.max_queued_bytes) {
      ++dropped_;
      return;
    }
    queue_.push_back(std::move(item));
    ++queued_ticks_;
    queued_bytes_ += size;
    peak_ticks_ = std::max(peak_ticks_, queued_ticks_);
    peak_bytes_ = std::max(peak_bytes_, queued_bytes_);
  }
  wake_.notify_one();
}

void Recorder::onCommand(const server::RobotCommand& command) {
  Item item;
  item.commands.push_back(command);
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || failed_) return;
    if (queued_commands_ >= params_.max_queued_commands) {
      ++dropped_commands_;
      return;
    }
    item.log_time_ns = last_tick_ns_;
    queue_.push_back(std::move(item));
    ++queued_commands_;
  }
  wake_.notify_one();
}

void Recorder::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && !thread_.joinable()) return;
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void Recorder::open() {
  writer_.start();
  std::map<std::string, std::uint16_t> schema_ids;
  for (const auto& c : sessionChannels(site_)) {
    if (!schema_ids.count(c.schema_name))
      schema_ids[c.schema_name] =
          writer_.addSchema(c.schema_name, c.schema_encoding, Bytes(c.schema_data.begin(), c.schema_data.end()));
    channel_[c.topic] = writer_.addChannel(schema_ids[c.schema_name], c.topic, c.message_encoding);
  }
  writer_.write(channel_[kSiteTopic], 0, 0, bytes(encoder_.site().data));
  const auto hello = foxgloveLog(0.0, LogLevel::kInfo, "recording site '" + site_.name + "'");
  writer_.write(channel_["/log"], 0, 0, bytes(hello.data));
}

void Recorder::write(const Item& item) {
  const std::uint64_t t = item.log_time_ns;
  for (const auto& m :
       encoder_.tick(item.inputs ? &*item.inputs : nullptr, item.snapshot.get(), item.images, item.commands))
    writer_.write(channel_[m.topic], t, t, bytes(m.data));
}

void Recorder::run() {
  try {
    open();
    log_.info("recording to " + params_.path);
    while (true) {
      std::deque<Item> batch;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        batch.swap(queue_);
        queued_ticks_ = queued_commands_ = queued_bytes_ = 0;
        if (batch.empty() && stopping_) break;
      }
      for (const auto& item : batch) write(item);
    }
    writer_.finish();
    const std::uint64_t dropped = this->dropped();
    log_.info("recording " + params_.path + " closed: " + std::to_string(writer_.messages()) + " messages, " +
              std::to_string(writer_.bytesWritten()) + " bytes" +
              (dropped ? ", " + std::to_string(dropped) + " ticks dropped (queue full)" : "") +
              (droppedCommands() ? ", " + std::to_string(droppedCommands()) + " commands dropped (queue full)" : ""));
  } catch (const std::exception& e) {
    // A full disk or an I/O error ends the recording, never the pipeline.
    log_.error("recording stopped: " + std::string(e.what()));
    std::lock_guard lock(mutex_);
    failed_ = true;
    queue_.clear();
  }
}

}  // namespace intent::recording
