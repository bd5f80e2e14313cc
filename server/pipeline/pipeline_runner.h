#pragma once
// Runs a Pipeline on its own thread, paced to wall-clock rate by an Asio timer, and publishes
// each snapshot with an atomic pointer swap. Everything that touches the pipeline (ticks,
// posted detections, goal changes) runs on that thread, so the pipeline needs no locks; other
// threads only read snapshots or post bounded work to it.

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

#include "app/log.h"
#include "pipeline/pipeline.h"

namespace intent::server {

// How the runner steps: live by default; a replay or reprocess supplies its own step and speed.
struct RunnerOptions {
  // Site time per wall time: 1 real time, 10 ten times faster, 0 as fast as the machine goes.
  double speed = 1.0;
  // Replaces pipeline.tick() when set: returns the tick's snapshot (null on ticks without
  // inference), nullopt when there is nothing left (the runner then stops ticking).
  std::function<std::optional<SnapshotPtr>(Pipeline&)> step;
  std::function<void()> finished;  // pipeline thread, once, after step returned nullopt
  // Pipeline thread, after every tick (the recorder); must not block.
  std::function<void(const Pipeline&, const SnapshotPtr&)> after_tick;
};

class PipelineRunner {
 public:
  using Listener = std::function<void(const SnapshotPtr&)>;
  static constexpr std::size_t kMaxQueuedPosts = 256;  // POST /v1/detections waiting for the pipeline

  PipelineRunner(std::unique_ptr<Pipeline> pipeline, Log& log, RunnerOptions options = {});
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
  const SiteConfig& site() const { return site_; }  // the configuration as loaded (immutable)

 private:
  void schedule();
  void onTick();

  std::unique_ptr<Pipeline> pipeline_;
  const SiteConfig site_;
  Log& log_;
  RunnerOptions options_;
  Listener listener_;
  boost::asio::io_context io_;
  boost::asio::steady_timer timer_;
  std::chrono::steady_clock::time_point next_tick_;
  std::chrono::nanoseconds period_;
  std::atomic<SnapshotPtr> latest_;
  std::atomic<std::size_t> queued_posts_{0};
  std::atomic<std::size_t> queued_work_{0};
  std::thread thread_;
  bool started_ = false;
};

}  // namespace intent::server
