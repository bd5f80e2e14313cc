#include "recording/replay_session.h"

#include <chrono>
#include <stdexcept>

#include "intent/mcap/mcap_reader.h"
#include "recording/session_record.h"
#include "snapshot/snapshot_json.h"

namespace intent::recording {

Recording loadRecording(const std::string& path) {
  const McapContents c = readMcap(path);
  const Channel* site = c.channel(kSiteTopic);
  const Channel* inputs = c.channel(kInputsTopic);
  const Channel* snapshot = c.channel(kSnapshotTopic);
  if (!site || !inputs || !snapshot)
    throw std::runtime_error(path + ": not an intentd recording (no /intent/ channels)");
  Recording r;
  r.truncated = c.truncated;
  bool have_site = false;
  const auto parse = [](const Bytes& b) { return nlohmann::json::parse(b.begin(), b.end()); };
  for (const auto& m : c.messages) {
    if (m.channel_id == site->id) {
      r.site_document = parse(m.data);
      have_site = true;
    } else if (m.channel_id == inputs->id) {
      r.ticks.push_back({inputsFromJson(parse(m.data)), std::nullopt});
    } else if (m.channel_id == snapshot->id && !r.ticks.empty()) {
      // Written right after the inputs of the same tick.
      r.ticks.back().snapshot = parse(m.data);
    }
  }
  if (!have_site) throw std::runtime_error(path + ": the recording has no site message");
  return r;
}

SnapshotReplay::SnapshotReplay(const Recording& recording, std::size_t history_length)
    : recording_(recording), history_(history_length) {}

std::optional<server::SnapshotPtr> SnapshotReplay::next() {
  if (next_ >= recording_.ticks.size()) return std::nullopt;
  const RecordedTick& t = recording_.ticks[next_++];
  if (!t.snapshot) return server::SnapshotPtr{};
  auto s = std::make_shared<server::Snapshot>(snapshotFromRecord(*t.snapshot));
  s->inputs_taken = std::chrono::steady_clock::now();
  // As live: the history grows on inference updates only (a snapshot published for arrived
  // data carries the last update's posteriors again), and agents gone from it lose theirs.
  if (!last_inference_stamp_ || s->inference_stamp_s != *last_inference_stamp_) {
    last_inference_stamp_ = s->inference_stamp_s;
    history_.update(s->inference_stamp_s, s->agents);
  }
  s->history = history_.entries();
  server::serialise(*s);
  return s;
}

}  // namespace intent::recording
