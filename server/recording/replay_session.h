#pragma once
// A recorded session read back (--replay, --reprocess): the site it ran, and per tick (clock
// and arrival) the inputs it took and, when it published one, the snapshot.

#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/tick_inputs.h"
#include "snapshot/posterior_history.h"
#include "snapshot/snapshot.h"

namespace intent::recording {

struct RecordedTick {
  server::TickInputs inputs;
  std::optional<nlohmann::json> snapshot;  // the /intent/snapshot record, when the tick published one
};

struct Recording {
  nlohmann::json site_document;
  std::vector<RecordedTick> ticks;
  bool truncated = false;  // read from a file without a summary (crashed): still usable
};

// Throws McapFormatError / McapIoError, or std::runtime_error when the file has no
// /intent/site message (not an intentd recording).
Recording loadRecording(const std::string& path);

// Plays the recorded snapshots back one tick at a time, rebuilding the per-agent
// posterior history that GET /v1/agents/{id} serves, as the live pipeline keeps it.
class SnapshotReplay {
 public:
  SnapshotReplay(const Recording& recording, std::size_t history_length);
  // The next tick's snapshot (nullptr on ticks that published none); nullopt after the last tick.
  std::optional<server::SnapshotPtr> next();
  std::size_t position() const { return next_; }

 private:
  const Recording& recording_;
  std::size_t next_ = 0;
  server::PosteriorHistory history_;
  std::optional<double> last_inference_stamp_;
};

}  // namespace intent::recording
