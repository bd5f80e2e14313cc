#pragma once
// The site's processing chain, one call per tick, no threads and no clock of its own (the
// caller says when to tick and, for an arrival tick, at what site time; wall-clock pacing is
// the runner's job). Two kinds of tick:
//
//   clock     site time k / tracking_hz: the demo world steps, simulated, replay and frames
//             cameras give the frames their rates have made due, posted detections are merged in
//   arrival   between two clock ticks, as soon as data from outside arrives (posted detections,
//             a DDS camera's belief): only that data is taken in, nothing on the clock moves
//
// and in each:
//
//   tracking     the site's MultiCameraTracker: a PTracking LocalTracker per camera with a
//                frame -> its belief; with the DDS camera nodes' beliefs (placed in site time
//                by their camera clocks), GlobalFusion -> person tracks with global ids
//   robots       on clock ticks, the site's robot fleet (robots/robot_fleet.h) plans every
//                robot, simulated and DDS alike; the demo world carries its robots' commands out
//   agents       tracks + robots (robots' poses are known, not tracked)
//   inference    counterfactual HRVO goal inference, every tracking_hz / inference_hz clock ticks
//   prediction   one joint HRVO rollout toward everyone's most likely goal
//   snapshot     immutable, serialised once: on inference ticks, and on any tick that took data
//                that arrived (its new tracks with the last inference's posteriors)
//
// Deterministic for a given site (seeded) and sequence of ticks and posted data.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameras/camera_source.h"
#include "common/parallel_for.h"
#include "inference/inference_stage.h"
#include "pipeline/latency_window.h"
#include "pipeline/tick_inputs.h"
#include "robots/robot_command.h"
#include "robots/robot_fleet.h"
#include "sim/demo_world.h"
#include "site/site_config.h"
#include "snapshot/posterior_history.h"
#include "snapshot/snapshot.h"
#include "tracking/multi_camera_tracker.h"

namespace intent::server {

struct PostedDetections {
  std::size_t camera = 0;      // index into the site's cameras
  double stamp_s = 0.0;        // as the source gave it (reported, not used for ordering)
  std::vector<Vec2> points_m;  // ground points
};

class Pipeline {
 public:
  static constexpr std::size_t kMaxPendingPoints = 4096;  // per camera, between two ticks
  // DDS beliefs, and DDS robot poses, taken between two ticks (each kind): what a tick keeps for
  // the recorder stays bounded under a flood. A real camera or robot sends about one per tick;
  // docs/dds.md measured 18 800 beliefs/s (630 per tick at 30 Hz) taken and fused.
  static constexpr std::size_t kMaxArrivalsPerTick = 4096;

  explicit Pipeline(SiteConfig site);  // throws std::invalid_argument on an unusable site

  // One clock tick, at site time nextClockStamp(). Returns the new snapshot on inference ticks
  // and when the tick took data that arrived (arrivalWaiting()), nullptr otherwise.
  SnapshotPtr tick();
  // An arrival tick at site time stamp_s, strictly between time() and nextClockStamp(): the
  // posted detections and received beliefs waiting are tracked and fused, and a snapshot is
  // published with the new tracks and the last inference's posteriors. Throws
  // std::invalid_argument for a stamp outside that range.
  SnapshotPtr tickOnArrival(double stamp_s);
  // Either kind with recorded inputs instead of the live sources (--reprocess): no simulation
  // step, no source is read, no truth to measure accuracy against.
  SnapshotPtr tick(TickInputs inputs);
  // Data arrived from outside (post(), receiveBelief()) since the last tick.
  bool arrivalWaiting() const { return arrived_; }
  // When that data reached the pipeline (server clock, the caller's): the earliest since the
  // last tick is carried by the snapshot that publishes it, for the arrival -> stream latency.
  void noteArrival(std::chrono::steady_clock::time_point at);
  // What the last tick took in (for the recorder), including the beliefs, robot poses and goal
  // set that arrived before it; tick(TickInputs) applies those the same way.
  const TickInputs& lastInputs() const { return inputs_; }
  // The velocity commands the fleet gave the robots this clock tick, simulated and DDS (empty on
  // arrival ticks and when reprocessing): the DDS bridge publishes the DDS ones.
  const std::vector<RobotCommand>& lastCommands() const { return commands_; }
  // The frames cameras' images the last live tick read and the site asks to record (every
  // record_every-th frame); empty on other ticks and when reprocessing.
  const std::vector<CameraImage>& lastImages() const { return images_; }

  // Queued for the next tick (an arrival tick when the runner is quick enough). Returns false
  // (and drops them) when the camera's queue is full.
  bool post(PostedDetections detections);
  // A belief from a camera node (source "dds"), already validated: fused at the next tick as
  // this camera's latest. Its stamp is on the camera's own clock; the tick that takes it places
  // it in site time (tracking::CameraClock, from the ticks' stamps at arrival), so that beliefs
  // of cameras out of step meet where their data were taken. false (and dropped) beyond
  // kMaxArrivalsPerTick since the last tick.
  bool receiveBelief(std::size_t camera, const tracking::Belief& belief);
  // An external (DDS) robot's pose, taken by the fleet at the last tick's site time: it joins
  // the agents as a robot while poses keep coming (within camera_stale_after_s of site time),
  // with the velocity measured from its poses, and a camera track on it is the robot, not a
  // person. source_stamp_s: the pose's own stamp (the robot's clock), if it carries one. false
  // (and dropped) beyond kMaxArrivalsPerTick since the last tick, or older than the newest pose.
  bool setRobotPose(const std::string& robot, Vec2 position_m, std::optional<double> source_stamp_s = std::nullopt);
  // Replaces the goal set; inference starts over (posteriors are over the old goals).
  void setGoals(std::vector<inference::Goal> goals);
  // Each of these is also kept for the next tick's inputs (TickInputs::beliefs, robot_poses,
  // goals), so that a recording replays them.

  // Where the tick runs its independent work (each camera's frame and filter, each agent's
  // inference and prediction, each agent's JSON): serial until set. Results are the same, bit for
  // bit, whatever the executor (tests/server/test_parallel_tick.cpp).
  void setExecutor(std::unique_ptr<ParallelFor> executor) { executor_ = std::move(executor); }

  const SiteConfig& site() const { return site_; }
  // The site's robots (thread-safe): the DDS bridge and the REST API set plans and read statuses.
  const std::shared_ptr<RobotFleet>& fleet() const { return fleet_; }
  double time() const { return stamp_; }  // the last tick's site time, s (0 before the first)
  double nextClockStamp() const { return static_cast<double>(clock_ticks_ + 1) / site_.rates.tracking_hz; }
  std::uint64_t ticks() const { return ticks_; }  // clock and arrival ticks
  std::uint64_t clockTicks() const { return clock_ticks_; }

 private:
  struct CameraState {
    std::unique_ptr<CameraSource> source;      // read on clock ticks; nullptr: fed from outside only
    std::vector<tracking::Detection> pending;  // posted since the last tick
    bool posted = false;                       // a post (maybe of no points) since the last tick
    std::optional<double> last_source_stamp_s;
    std::optional<double> last_data_s;  // site time of the last frame with data
    std::deque<double> frames_s;        // site times of recent frames, for the rate
    std::size_t last_detections = 0;

    // A frame (maybe of no detections) at site time stamp_s: what GET /v1/cameras reports
    // (live or stale, rate, last count), the same for live sources and a reprocess.
    void noteFrame(double stamp_s, std::size_t detections) {
      last_data_s = stamp_s;
      frames_s.push_back(stamp_s);
      last_detections = detections;
    }
    // The rate counts the frames of the last kRateWindow_s.
    void forgetOldFrames(double now_s) {
      while (!frames_s.empty() && frames_s.front() <= now_s - kRateWindow_s) frames_s.pop_front();
    }
  };
  static constexpr double kRateWindow_s = 2.0;
  // Robots share the inference id space with fused tracks (which count up from 1).
  static constexpr std::uint64_t kRobotIdBase = std::uint64_t{1} << 62;
  // A person is tracked (Accuracy) by an agent within this of them.
  static constexpr double kAccuracyGate_m = 0.75;

  // tick() and tickOnArrival() once the stamp is known: the live sources read, then process().
  SnapshotPtr liveTick(double stamp_s, bool on_clock);
  // An arrival tick's stamp is after the last tick's and before the next clock tick's.
  bool betweenTicks(double stamp_s) const;
  TickInputs gatherInputs(double stamp, bool on_clock);
  // --reprocess: what arrived before the recorded tick, applied as it was live (before site time
  // advances). pipeline/tick_arrivals.cpp.
  void applyArrivals(const TickInputs& recorded);
  // Moves what arrived since the last tick into the tick's inputs.
  void takeArrivals(TickInputs& in);
  // A clock tick's frames from the cameras read on the clock (each one's due frame, if any).
  void readSources(double stamp, const std::vector<Vec2>& people, TickInputs& in);
  SnapshotPtr process(TickInputs inputs);
  // Inference and prediction on an inference tick (pipeline/inference_tick.cpp).
  void runInference(double stamp);
  // A clock tick's robots (pipeline/robots_tick.cpp): the demo world's robots' poses to the fleet,
  // one planning tick for every robot, then the demo world's robots carry theirs out.
  void commandRobots();
  // The tick's snapshot, serialised (pipeline/snapshot_build.cpp).
  SnapshotPtr buildSnapshot(double stamp, bool inference_tick);
  // What GET /v1/cameras reports of each camera at site time stamp.
  std::vector<CameraView> cameraViews(double stamp) const;
  // The demo world's people against the agents, now (core/metrics/nearest_pairs.h), and the
  // goal hits so far: on inference ticks of a live simulated site only.
  void measureAccuracy(Accuracy& acc, const std::vector<AgentView>& agents);
  std::string robotId(std::size_t body) const;
  // The velocity this tick's planner commanded the demo robot (commands_), if it gave one.
  std::optional<Vec2> commandTo(const std::string& robot) const;

  SiteConfig site_;
  std::unique_ptr<ParallelFor> executor_ = std::make_unique<SerialFor>();
  std::shared_ptr<RobotFleet> fleet_;
  std::map<std::string, std::uint64_t> external_ids_;  // a DDS robot's id in inference's id space
  std::optional<sim::DemoWorld> world_;
  std::vector<CameraState> cameras_;
  std::optional<tracking::MultiCameraTracker> tracking_;  // set by the constructor
  // Goal inference and prediction, the tick rules intent-eval paths replays (core/inference/inference_stage.h).
  std::unique_ptr<inference::InferenceStage> inference_;
  TickInputs inputs_;                               // the current (last) tick's
  std::vector<RobotInput> robots_;                  // the last clock tick's (arrival ticks move no robot)
  std::vector<CameraImage> images_;                 // the current (last) tick's, for the recorder
  std::vector<RobotCommand> commands_;              // the current (last) tick's robot commands
  TickInputs arrivals_;                             // goals, beliefs, robot poses since the last tick
  bool reprocessing_ = false;                       // inputs come from a recording
  std::vector<tracking::Track> tracks_;             // the last fusion's output
  std::map<std::uint64_t, std::string> agent_ids_;  // inference id -> API id, last inference tick
  PosteriorHistory history_;
  Accuracy accuracy_;             // measured on inference ticks
  double stamp_ = 0.0;            // the last tick's site time
  double inference_stamp_ = 0.0;  // the last inference tick's
  std::uint64_t ticks_ = 0, clock_ticks_ = 0;
  std::uint64_t snapshots_ = 0;
  std::uint64_t ticks_per_inference_ = 3;
  std::uint64_t goal_samples_ = 0, goal_hits_ = 0;
  bool arrived_ = false;                                                  // data from outside since the last tick
  std::optional<std::chrono::steady_clock::time_point> arrived_at_;       // earliest, since the last tick
  std::optional<std::chrono::steady_clock::time_point> tick_arrived_at_;  // the current tick's
  std::chrono::steady_clock::time_point inputs_taken_{};                  // of the current tick
  LatencyWindow detections_ms_, local_ms_, fusion_ms_, inference_ms_, prediction_ms_, snapshot_ms_;
  // Inference or prediction updates refused (std::invalid_argument): the tick goes on with the
  // last beliefs or no paths, and /metrics shows the count (intent_pipeline_refusals_total).
  std::uint64_t inference_refusals_ = 0, prediction_refusals_ = 0;
};

}  // namespace intent::server
