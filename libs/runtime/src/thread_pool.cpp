#include "intent/runtime/thread_pool.h"

#include <algorithm>

namespace intent::runtime {

ThreadPool::ThreadPool(std::size_t workers) {
  if (workers == 0) workers = std::max(1u, std::thread::hardware_concurrency());
  threads_.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) threads_.emplace_back([this, w] { workerLoop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void ThreadPool::drain(std::size_t worker) {
  for (;;) {
    const std::size_t begin = next_.fetch_add(chunk_);
    if (begin >= iterations_) return;
    (*body_)(worker, begin, std::min(iterations_, begin + chunk_));
  }
}

void ThreadPool::run(std::size_t iterations, const Body& body) {
  if (iterations == 0) return;
  if (threads_.empty() || iterations == 1) {
    body(0, 0, iterations);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    iterations_ = iterations;
    // About eight chunks per worker: enough to balance, few enough to keep the counter cold.
    chunk_ = std::max<std::size_t>(1, iterations / (8 * workerCount()));
    next_.store(0);
    open_ = true;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  // Every chunk is handed out: a worker that has not woken yet stays out (open_), and only the
  // ones still inside a chunk are waited for. On a busy machine a worker may not be scheduled
  // for milliseconds; waiting for it to wake only to find nothing left cost more than the work.
  std::unique_lock lock(mutex_);
  open_ = false;
  done_.wait(lock, [this] { return joined_ == 0; });
  body_ = nullptr;
}

void ThreadPool::workerLoop(std::size_t worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || (open_ && generation_ != seen); });
      if (stopping_) return;
      seen = generation_;
      ++joined_;
    }
    drain(worker);
    bool last = false;
    {
      std::lock_guard lock(mutex_);
      last = --joined_ == 0;
    }
    if (last) done_.notify_one();
  }
}

}  // namespace intent::runtime
