#include "pipeline/pipeline_runner.h"

#include <boost/asio/post.hpp>

#include <string>

namespace intent::server {

PipelineRunner::PipelineRunner(std::unique_ptr<Pipeline> pipeline, Log& log, RunnerOptions options)
    : pipeline_(std::move(pipeline)),
      site_(pipeline_->site()),
      log_(log),
      options_(std::move(options)),
      timer_(io_),
      period_(options_.speed > 0.0
                  ? std::chrono::nanoseconds(static_cast<long long>(1e9 / site_.rates.tracking_hz / options_.speed))
                  : std::chrono::nanoseconds(0)) {}

PipelineRunner::~PipelineRunner() { stop(); }

void PipelineRunner::start() {
  if (started_) return;
  started_ = true;
  next_tick_ = std::chrono::steady_clock::now();
  schedule();
  thread_ = std::thread([this] {
    try {
      io_.run();
    } catch (const std::exception& e) {
      log_.error(std::string("pipeline stopped: ") + e.what());
    }
  });
}

void PipelineRunner::stop() {
  if (!started_) return;
  boost::asio::post(io_, [this] {
    timer_.cancel();
    io_.stop();
  });
  if (thread_.joinable()) thread_.join();
  started_ = false;
}

void PipelineRunner::schedule() {
  next_tick_ += period_;
  const auto now = std::chrono::steady_clock::now();
  // More than a second behind (a stalled machine, a debugger): do not race through the backlog,
  // resume the rate from now. Site time still advances one period per tick.
  if (now - next_tick_ > std::chrono::seconds(1)) next_tick_ = now;
  timer_.expires_at(next_tick_);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) onTick();
  });
}

void PipelineRunner::onTick() {
  SnapshotPtr snapshot;
  try {
    if (options_.step) {
      auto next = options_.step(*pipeline_);
      if (!next) {
        if (options_.finished) options_.finished();
        return;  // nothing left to play: keep serving the last snapshot
      }
      snapshot = std::move(*next);
    } else {
      snapshot = pipeline_->tick();
    }
  } catch (const std::exception& e) {
    log_.error(std::string("pipeline tick failed: ") + e.what());
  }
  if (options_.after_tick) options_.after_tick(*pipeline_, snapshot);
  if (snapshot) {
    latest_.store(snapshot, std::memory_order_release);
    if (listener_) listener_(snapshot);
  }
  schedule();
}

bool PipelineRunner::post(PostedDetections detections) {
  if (queued_posts_.fetch_add(1) >= kMaxQueuedPosts) {
    queued_posts_.fetch_sub(1);
    return false;
  }
  boost::asio::post(io_, [this, d = std::move(detections)]() mutable {
    queued_posts_.fetch_sub(1);
    if (!pipeline_->post(std::move(d))) log_.warn("detections dropped: the camera's queue is full");
  });
  return true;
}

bool PipelineRunner::postWork(std::function<void(Pipeline&)> work) {
  if (queued_work_.fetch_add(1) >= kMaxQueuedWork) {
    queued_work_.fetch_sub(1);
    return false;
  }
  boost::asio::post(io_, [this, w = std::move(work)] {
    queued_work_.fetch_sub(1);
    try {
      w(*pipeline_);
    } catch (const std::exception& e) {
      log_.warn(std::string("transport input refused by the pipeline: ") + e.what());
    }
  });
  return true;
}

void PipelineRunner::setGoals(std::vector<inference::Goal> goals) {
  boost::asio::post(io_, [this, g = std::move(goals)]() mutable {
    try {
      pipeline_->setGoals(std::move(g));
      log_.info("goals replaced; inference restarted");
    } catch (const std::exception& e) {
      log_.warn(std::string("goals refused by inference: ") + e.what());
    }
  });
}

}  // namespace intent::server
