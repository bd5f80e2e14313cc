#pragma once
// Runs a Pipeline on its own thread and publishes each snapshot with an atomic pointer swap.
// Live, it ticks on the clock (an Asio timer at tracking_hz of wall time) and, as soon as data
// arrives from outside (a posted frame, a DDS belief), in an arrival tick of its own, by the rules
// of TickSchedule (runner/tick_schedule.h); a replay or reprocess steps through its recording
// instead. Everything that touches the pipeline (ticks, posted detections, goal changes) runs on
// that thread, so the pipeline needs no locks; other threads only read snapshots or post bounded
// work to it.

#include <utility>  // before Asio: Boost 1.74 + g++ 12 in C++20 mode need it first

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "intent/observability/log.h"
#include "pipeline/pipeline.h"
#include "runner/tick_schedule.h"

namespace intent::server {

// How the runner steps: live by default; a replay or reprocess supplies its own step and speed.
struct RunnerOptions {
  // Site time per wall time: 1 real time, 10 ten times faster, 0 as fast as the machine goes.
  double speed = 1.0;
  // Replaces the live ticks when set: returns the tick's snapshot (null on ticks that publish
  // none), nullopt when there is nothing left (the runner then stops ticking).
  std::function<std::optional<SnapshotPtr>(Pipeline&)> step;
  // With step: the site time of the tick step() plays next (nullopt at the end), so that a
  // recording is paced by its own stamps (arrival ticks fall between clock ticks); unset, each
  // step takes one tracking period.
  std::function<std::optional<double>()> next_stamp;
  std::function<void()> finished;  // pipeline thread, once, after step returned nullopt
  // Pipeline thread, after every tick (the recorder); must not block.
  std::function<void(const Pipeline&, const SnapshotPtr&)> after_tick;
  // Pipeline thread, after every live tick: its wall time, how late a clock tick started after
  // it was due (0 for an arrival tick), and the clock periods the schedule has given up so far.
  std::function<void(std::chrono::nanoseconds took, std::chrono::nanoseconds late, std::uint64_t dropped)> tick_timed;
};

class PipelineRunner {
 public:
  using Listener = std::function<void(const SnapshotPtr&)>;
  static constexpr std::size_t kMaxQueuedPosts = 256;  // POST /v1/detections waiting for the pipeline

  PipelineRunner(std::unique_ptr<Pipeline> pipeline, observability::Log& log, RunnerOptions options = {});
  ~PipelineRunner();

  // Called on the pipeline thread with every new snapshot; must not block (post elsewhere).
  void setListener(Listener listener) { listener_ = std::move(listener); }
  void start();
  void stop();  // idempotent; joins the thread

  SnapshotPtr latest() const { return latest_.load(std::memory_order_acquire); }
  // false when too many posts are already waiting (the caller answers 503).
  bool post(PostedDetections detections);
  void setGoals(std::vector<inference::Goal> goals);
  // Runs work on the pipeline thread (transports feeding the pipeline: DDS beliefs, robot
  // poses). false, and dropped, when kMaxQueuedWork items are already waiting: a flood from the
  // network must not grow memory without bound.
  static constexpr std::size_t kMaxQueuedWork = 1024;
  bool postWork(std::function<void(Pipeline&)> work);
  // The same for data to be tracked and published at once (a DDS belief): live, the pipeline
  // ticks for it as post() does for detections.
  bool postArrival(std::function<void(Pipeline&)> work);
  const SiteConfig& site() const { return site_; }  // the configuration as loaded (immutable)
  // The pipeline's robot fleet, which is thread-safe: the transports and the API use it directly.
  const std::shared_ptr<RobotFleet>& fleet() const { return fleet_; }

 private:
  using Clock = std::chrono::steady_clock;
  bool enqueue(std::function<void(Pipeline&)> work, bool arrival);
  // Live: runs whatever ticks are due now, then sets the timer for the next one.
  void wake();
  void arrived(Clock::time_point at);
  void runLive(TickSchedule::Kind kind, Clock::time_point now);
  // Replay / reprocess: one step of the recording, then the timer for the next.
  void step();
  void scheduleStep();
  void arm(Clock::time_point at, void (PipelineRunner::*handler)());
  void publish(const SnapshotPtr& snapshot);

  std::unique_ptr<Pipeline> pipeline_;
  const SiteConfig site_;
  const std::shared_ptr<RobotFleet> fleet_;
  observability::Log& log_;
  RunnerOptions options_;
  Listener listener_;
  boost::asio::io_context io_;
  boost::asio::steady_timer timer_;
  std::uint64_t timer_generation_ = 0;    // a handler from an earlier arm() does nothing
  std::optional<TickSchedule> schedule_;  // live
  bool wake_posted_ = false;              // live: a wake() is queued behind the arrivals
  // Replay pacing: wall time of site time anchor_stamp_ (re-anchored when far behind).
  Clock::time_point anchor_wall_, next_step_;
  double anchor_stamp_ = 0.0;
  std::chrono::nanoseconds period_;
  std::atomic<SnapshotPtr> latest_;
  std::atomic<std::size_t> queued_posts_{0};
  std::atomic<std::size_t> queued_work_{0};
  std::thread thread_;
  bool started_ = false;
};

}  // namespace intent::server
