#include "recording/recorder.h"

#include <algorithm>
#include <cmath>

#include "recording/camera_messages.h"
#include "recording/foxglove_messages.h"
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

Recorder::Recorder(RecorderParams params, const server::SiteConfig& site, server::Log& log)
    : params_(std::move(params)), site_(site), log_(log), writer_(params_.path, params_.mcap) {
  for (const auto& c : site_.cameras) camera_ids_.push_back(c.id);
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
  const auto json_channel = [&](const char* topic, std::string schema) {
    const auto sid = writer_.addSchema(topic, "jsonschema", Bytes(schema.begin(), schema.end()));
    channel_[topic] = writer_.addChannel(sid, topic, "json");
  };
  json_channel(kSiteTopic, siteChannelSchema());
  json_channel(kInputsTopic, inputsChannelSchema());
  json_channel(kSnapshotTopic, snapshotChannelSchema());
  json_channel(kCommandsTopic, commandsChannelSchema());
  std::map<std::string, std::uint16_t> schema_ids;
  for (const auto& t : foxgloveTopics()) {
    if (!schema_ids.count(t.schema)) {
      const std::string set = foxgloveDescriptorSet(t.schema);
      schema_ids[t.schema] = writer_.addSchema(t.schema, "protobuf", Bytes(set.begin(), set.end()));
    }
    channel_[t.topic] = writer_.addChannel(schema_ids[t.schema], t.topic, "protobuf");
  }
  // A frames camera's images and calibration, on channels of their own per camera.
  for (const auto& c : site_.cameras) {
    if (c.source != "frames") continue;
    for (const auto& t : cameraTopics(c.id)) {
      if (!schema_ids.count(t.schema)) {
        const std::string set = cameraDescriptorSet(t.schema);
        schema_ids[t.schema] = writer_.addSchema(t.schema, "protobuf", Bytes(set.begin(), set.end()));
      }
      channel_[t.topic] = writer_.addChannel(schema_ids[t.schema], t.topic, "protobuf");
    }
  }
  const std::string site = site_.document.dump();
  writer_.write(channel_[kSiteTopic], 0, 0, bytes(site));
  const auto hello = foxgloveLog(0.0, LogLevel::kInfo, "recording site '" + site_.name + "'");
  writer_.write(channel_["/log"], 0, 0, bytes(hello.data));
}

void Recorder::writeCommand(std::uint64_t t, const server::RobotCommand& command) {
  const std::string json = commandJson(command).dump();
  writer_.write(channel_[kCommandsTopic], t, t, bytes(json));
  writer_.write(channel_["/robots/commands"], t, t, bytes(foxgloveCommandArrow(command).data));
}

void Recorder::write(const Item& item) {
  const std::uint64_t t = item.log_time_ns;
  for (const auto& c : item.commands) writeCommand(t, c);
  if (!item.inputs) return;  // a command alone
  const std::string inputs = inputsJson(*item.inputs, camera_ids_).dump();
  writer_.write(channel_[kInputsTopic], t, t, bytes(inputs));
  for (const auto& image : item.images) {
    const auto& camera = site_.cameras.at(image.camera);
    // The calibration goes with every image: a reader joining anywhere (or seeking) has it.
    for (const auto& m : cameraMessages(image, camera.id, camera.frames.tsai))
      writer_.write(channel_[m.topic], t, t, bytes(m.data));
  }
  if (!item.snapshot) return;
  const auto& s = *item.snapshot;
  const std::string snap = snapshotRecordJson(s).dump();
  writer_.write(channel_[kSnapshotTopic], t, t, bytes(snap));
  for (const auto& m : foxgloveMessages(s, site_)) writer_.write(channel_[m.topic], t, t, bytes(m.data));

  std::vector<std::string> now;
  for (const auto& a : s.agents) now.push_back(a.id);
  std::sort(now.begin(), now.end());
  std::vector<std::string> came, went;
  std::set_difference(now.begin(), now.end(), last_agents_.begin(), last_agents_.end(), std::back_inserter(came));
  std::set_difference(last_agents_.begin(), last_agents_.end(), now.begin(), now.end(), std::back_inserter(went));
  for (const auto& id : came)
    writer_.write(channel_["/log"], t, t, bytes(foxgloveLog(s.stamp_s, LogLevel::kInfo, "agent " + id + " appeared").data));
  for (const auto& id : went)
    writer_.write(channel_["/log"], t, t, bytes(foxgloveLog(s.stamp_s, LogLevel::kInfo, "agent " + id + " left").data));
  last_agents_ = std::move(now);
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
