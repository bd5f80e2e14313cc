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

void Recorder::onTick(const server::TickInputs& inputs, const server::SnapshotPtr& snapshot,
                      const std::vector<server::CameraImage>& images) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || failed_) return;
    if (queue_.size() >= params_.max_queued_ticks) {
      ++dropped_;
      return;
    }
    queue_.push_back({inputs, snapshot, images});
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

void Recorder::write(const Item& item) {
  const std::uint64_t t = nanos(item.inputs.stamp_s);
  const std::string inputs = inputsJson(item.inputs, camera_ids_).dump();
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
        if (batch.empty() && stopping_) break;
      }
      for (const auto& item : batch) write(item);
    }
    writer_.finish();
    const std::uint64_t dropped = this->dropped();
    log_.info("recording " + params_.path + " closed: " + std::to_string(writer_.messages()) + " messages, " +
              std::to_string(writer_.bytesWritten()) + " bytes" +
              (dropped ? ", " + std::to_string(dropped) + " ticks dropped (queue full)" : ""));
  } catch (const std::exception& e) {
    // A full disk or an I/O error ends the recording, never the pipeline.
    log_.error("recording stopped: " + std::string(e.what()));
    std::lock_guard lock(mutex_);
    failed_ = true;
    queue_.clear();
  }
}

}  // namespace intent::recording
