#include "runner/pipeline_runner.h"

#include <boost/asio/post.hpp>

#include <cmath>
#include <string>

namespace intent::server {

PipelineRunner::PipelineRunner(std::unique_ptr<Pipeline> pipeline, observability::Log& log, RunnerOptions options)
    : pipeline_(std::move(pipeline)),
      site_(pipeline_->site()),
      fleet_(pipeline_->fleet()),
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
  const auto now = Clock::now();
  if (options_.step) {
    anchor_wall_ = next_step_ = now;
    anchor_stamp_ = 0.0;
    boost::asio::post(io_, [this] { scheduleStep(); });
  } else {
    TickScheduleParams p;
    p.tracking_hz = site_.rates.tracking_hz;
    p.min_interval = std::chrono::nanoseconds(std::llround(site_.rates.min_tick_interval_ms * 1e6));
    schedule_.emplace(p, now);
    boost::asio::post(io_, [this] { wake(); });
  }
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

void PipelineRunner::arm(Clock::time_point at, void (PipelineRunner::*handler)()) {
  // expires_at() cancels the wait before, but a handler whose timer had already expired is
  // queued with success: the generation tells it that it is stale.
  const std::uint64_t generation = ++timer_generation_;
  timer_.expires_at(at);
  timer_.async_wait([this, generation, handler](const boost::system::error_code& ec) {
    if (!ec && generation == timer_generation_) (this->*handler)();
  });
}

void PipelineRunner::publish(const SnapshotPtr& snapshot) {
  if (options_.after_tick) options_.after_tick(*pipeline_, snapshot);
  if (snapshot) {
    latest_.store(snapshot, std::memory_order_release);
    if (listener_) listener_(snapshot);
  }
}

void PipelineRunner::wake() {
  for (;;) {
    const auto now = Clock::now();
    const auto next = schedule_->next(now, pipeline_->arrivalWaiting());
    if (next.at > now) {
      arm(next.at, &PipelineRunner::wake);
      return;
    }
    runLive(next.kind, now);  // then, with nothing waiting, the next one is at least min_interval away
  }
}

void PipelineRunner::runLive(TickSchedule::Kind kind, Clock::time_point now) {
  const auto late = kind == TickSchedule::Kind::kClock ? std::max(now - schedule_->clockDue(), Clock::duration{0})
                                                       : Clock::duration{0};
  SnapshotPtr snapshot;
  try {
    if (kind == TickSchedule::Kind::kClock) snapshot = pipeline_->tick();
    else
      snapshot = pipeline_->tickOnArrival(schedule_->arrivalStamp(now, pipeline_->time(), pipeline_->nextClockStamp()));
  } catch (const std::exception& e) {
    log_.error(std::string("pipeline tick failed: ") + e.what());
  }
  schedule_->ticked(kind, now);
  if (options_.tick_timed) options_.tick_timed(Clock::now() - now, late, schedule_->droppedPeriods());
  publish(snapshot);
}

void PipelineRunner::arrived(Clock::time_point at) {
  pipeline_->noteArrival(at);
  // A replay or reprocess plays its recording; what is posted meanwhile waits for its ticks.
  if (!schedule_ || wake_posted_) return;
  // Queued behind whatever else has already arrived, so that one tick takes all of it.
  wake_posted_ = true;
  boost::asio::post(io_, [this] {
    wake_posted_ = false;
    wake();
  });
}

void PipelineRunner::scheduleStep() {
  const auto now = Clock::now();
  if (options_.next_stamp && options_.speed > 0.0) {
    const auto stamp = options_.next_stamp();
    if (stamp) {
      next_step_ = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>((*stamp - anchor_stamp_) / options_.speed));
      // More than a second behind: resume from now rather than race through the backlog.
      if (now - next_step_ > std::chrono::seconds(1)) {
        anchor_wall_ = next_step_ = now;
        anchor_stamp_ = *stamp;
      }
    } else {
      next_step_ = now;  // the end: step() says so
    }
  } else {
    next_step_ += period_;
    if (now - next_step_ > std::chrono::seconds(1)) next_step_ = now;
  }
  arm(next_step_, &PipelineRunner::step);
}

void PipelineRunner::step() {
  SnapshotPtr snapshot;
  try {
    auto next = options_.step(*pipeline_);
    if (!next) {
      if (options_.finished) options_.finished();
      return;  // nothing left to play: keep serving the last snapshot
    }
    snapshot = std::move(*next);
  } catch (const std::exception& e) {
    log_.error(std::string("pipeline tick failed: ") + e.what());
  }
  publish(snapshot);
  scheduleStep();
}

bool PipelineRunner::post(PostedDetections detections) {
  if (queued_posts_.fetch_add(1) >= kMaxQueuedPosts) {
    queued_posts_.fetch_sub(1);
    return false;
  }
  const auto at = Clock::now();
  boost::asio::post(io_, [this, d = std::move(detections), at]() mutable {
    queued_posts_.fetch_sub(1);
    if (!pipeline_->post(std::move(d))) {
      log_.warn("detections dropped: the camera's queue is full");
      return;
    }
    arrived(at);
  });
  return true;
}

bool PipelineRunner::enqueue(std::function<void(Pipeline&)> work, bool arrival) {
  if (queued_work_.fetch_add(1) >= kMaxQueuedWork) {
    queued_work_.fetch_sub(1);
    return false;
  }
  const auto at = Clock::now();
  boost::asio::post(io_, [this, w = std::move(work), arrival, at] {
    queued_work_.fetch_sub(1);
    try {
      w(*pipeline_);
    } catch (const std::exception& e) {
      log_.warn(std::string("transport input refused by the pipeline: ") + e.what());
      return;
    }
    if (arrival) arrived(at);
  });
  return true;
}

bool PipelineRunner::postWork(std::function<void(Pipeline&)> work) { return enqueue(std::move(work), false); }

bool PipelineRunner::postArrival(std::function<void(Pipeline&)> work) { return enqueue(std::move(work), true); }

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
