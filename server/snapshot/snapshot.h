#pragma once
// One published tick's view of the world (an inference tick, or a tick that took data arriving
// from outside: new tracks, the last inference's posteriors), immutable once published. Readers (REST, WebSocket,
// /metrics) hold a shared_ptr to it for as long as they need and never block the pipeline.
// The JSON bodies that every client asks for are serialised once, here, when the pipeline
// builds the snapshot: serving GET /v1/agents is a pointer copy and a socket write.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/vec2.h"
#include "inference/goal_set.h"
#include "inference/motion_fit.h"

namespace intent::server {

struct AgentView {
  std::string id;  // "p<track>" for a tracked person, the configured id for a robot
  bool robot = false;
  Vec2 position, velocity;            // m, m/s
  std::optional<Vec2> command;        // m/s, a simulated robot's planner command this tick
  inference::Covariance2 covariance;  // position, m^2
  std::vector<double> posterior;      // over Snapshot::goals, sums to 1
  int most_likely_goal = 0;           // goal id
  double expected_time_to_goal_s = 0.0;
  std::vector<Vec2> predicted_path;  // m, every prediction step
};

struct TrackView {
  std::uint64_t id = 0;
  Vec2 position, velocity;
  inference::Covariance2 covariance;
  double age_s = 0.0;
};

struct CameraView {
  std::string id;
  std::string source;  // its kind as the site file names it (cameraKindName): "simulated", "external", "replay",
                       // "frames", "dds"
  bool live = false;
  double rate_hz = 0.0;                // measured over the last two seconds of site time
  std::optional<double> last_stamp_s;  // the last frame's stamp (as the source gave it)
  std::size_t last_detections = 0;
};

struct StageLatency {
  std::string stage;  // "detections", "local_tracking", "fusion", "inference", "prediction", "snapshot"
  double last_ms = 0.0;
  double mean_ms = 0.0;  // over the last 100 runs
  double max_ms = 0.0;   // over the last 100 runs
  std::uint64_t runs = 0;
};

// How well the pipeline recovers the simulated truth (demo sites only).
struct Accuracy {
  bool available = false;
  std::size_t truth_people = 0;
  std::size_t matched_people = 0;         // tracked within 0.75 m of a true person now
  double mean_position_error_m = 0.0;     // over matched people now
  double goal_accuracy = 0.0;             // matched people whose most likely goal is their true goal, now
  double goal_accuracy_cumulative = 0.0;  // the same over every inference tick so far
  std::uint64_t goal_samples = 0;
};

struct HistoryEntry {
  double stamp_s;
  std::vector<double> posterior;
};

struct Snapshot {
  std::uint64_t tick = 0;  // snapshots published since start
  // When this tick took its camera frames (server clock): the start of the "tick took the
  // detection -> stream message written" latency.
  std::chrono::steady_clock::time_point inputs_taken{};
  // When the earliest of the outside data this tick took reached the pipeline (a POST accepted,
  // a DDS belief handed over; server clock), if it took any: "arrived -> message written".
  std::optional<std::chrono::steady_clock::time_point> arrived;
  double stamp_s = 0.0;            // site time, s
  double inference_stamp_s = 0.0;  // site time of the inference update the posteriors and paths are from
  std::vector<inference::Goal> goals;
  std::vector<AgentView> agents;
  std::vector<TrackView> tracks;
  std::vector<CameraView> cameras;
  std::vector<StageLatency> latencies;
  std::uint64_t inference_refusals = 0;   // inference updates refused since start (pipeline.h)
  std::uint64_t prediction_refusals = 0;  // path predictions refused since start
  Accuracy accuracy;
  // Per agent id, oldest first. Entries are shared with the pipeline's history and with other
  // snapshots (immutable once made): publishing copies pointers, not every posterior again.
  std::map<std::string, std::vector<std::shared_ptr<const HistoryEntry>>> history;

  // Serialised once per tick.
  std::shared_ptr<const std::string> agents_json;  // GET /v1/agents
  std::shared_ptr<const std::string> tracks_json;  // GET /v1/tracks
  std::shared_ptr<const std::string> stream_json;  // one WS /v1/stream message, unfiltered
  // The stream message as a tree, for filtered and CBOR subscriptions and the recorder: built
  // the first time one of them asks (streamDocument(), snapshot/snapshot_json.h), not by the
  // tick; at 1000 agents building and freeing it was a fifth of the tick.
  struct LazyDocument {
    std::once_flag once;
    nlohmann::json document;
  };
  std::shared_ptr<LazyDocument> stream_tree = std::make_shared<LazyDocument>();
};

using SnapshotPtr = std::shared_ptr<const Snapshot>;

}  // namespace intent::server
