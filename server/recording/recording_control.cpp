#include "recording/recording_control.h"

#include <algorithm>
#include <stdexcept>

namespace intent::server {

RecordingControl::RecordingControl(const SiteConfig& site, observability::Log& log, std::string directory)
    : site_(site), log_(log), directory_(std::move(directory)) {}

RecordingControl::~RecordingControl() { stop(); }

void RecordingControl::start(const std::string& path) {
  std::lock_guard lock(mutex_);
  if (active_.load()) throw std::logic_error("a recording is already running: " + active_path_);
  active_.store(std::make_shared<recording::Recorder>(recording::RecorderParams{path}, site_, log_));
  active_path_ = path;
}

bool RecordingControl::validName(const std::string& name) {
  return !name.empty() && name.size() <= 64 && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

std::string RecordingControl::startNamed(const std::string& name) {
  if (!validName(name))
    throw std::invalid_argument("name must be 1 to 64 of A-Z a-z 0-9 _ - . and not start with a dot");
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  std::string file = name;
  if (!file.ends_with(".mcap")) file += ".mcap";
  const std::string path = (std::filesystem::path(directory_) / file).string();
  start(path);
  return path;
}

bool RecordingControl::stop() {
  std::shared_ptr<recording::Recorder> r;
  {
    std::lock_guard lock(mutex_);
    r = active_.exchange(nullptr);
    active_path_.clear();
  }
  if (!r) return false;
  r->stop();  // drains and writes the summary; the pipeline thread may still hold a copy briefly
  return true;
}

void RecordingControl::onTick(const TickInputs& inputs, const SnapshotPtr& snapshot,
                              const std::vector<CameraImage>& images, const std::vector<RobotCommand>& commands) {
  if (auto r = active_.load()) r->onTick(inputs, snapshot, images, commands);
}

void RecordingControl::onCommand(const RobotCommand& command) {
  if (auto r = active_.load()) r->onCommand(command);
}

void RecordingControl::writeMetrics(std::ostream& out) const {
  const auto r = active_.load();
  if (!r) return;
  const auto q = r->queueStats();
  out << "# HELP intent_recorder_queued_ticks Ticks waiting for the recorder thread (peak: the most since start).\n"
         "# TYPE intent_recorder_queued_ticks gauge\n"
      << "intent_recorder_queued_ticks{stat=\"now\"} " << q.ticks << '\n'
      << "intent_recorder_queued_ticks{stat=\"peak\"} " << q.peak_ticks << '\n'
      << "# HELP intent_recorder_queued_bytes Estimated input bytes those ticks hold (peak: the most since start).\n"
         "# TYPE intent_recorder_queued_bytes gauge\n"
      << "intent_recorder_queued_bytes{stat=\"now\"} " << q.bytes << '\n'
      << "intent_recorder_queued_bytes{stat=\"peak\"} " << q.peak_bytes << '\n'
      << "# HELP intent_recorder_queued_commands Robot commands waiting for the recorder thread.\n"
         "# TYPE intent_recorder_queued_commands gauge\n"
      << "intent_recorder_queued_commands " << q.commands << '\n'
      << "# HELP intent_recorder_dropped_total Ticks and commands dropped because the queue was full.\n"
         "# TYPE intent_recorder_dropped_total counter\n"
      << "intent_recorder_dropped_total{kind=\"tick\"} " << r->dropped() << '\n'
      << "intent_recorder_dropped_total{kind=\"command\"} " << r->droppedCommands() << '\n';
}

nlohmann::json RecordingControl::list() const {
  nlohmann::json files = nlohmann::json::array();
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(directory_, ec)) {
    if (!e.is_regular_file(ec) || e.path().extension() != ".mcap") continue;
    files.push_back({{"name", e.path().filename().string()}, {"bytes", e.file_size(ec)}});
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a["name"] < b["name"]; });
  std::lock_guard lock(mutex_);
  return {{"directory", directory_},
          {"active", active_path_.empty() ? nlohmann::json(nullptr) : nlohmann::json(active_path_)},
          {"recordings", files}};
}

}  // namespace intent::server
