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
  if (threads_.empty()) {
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
    busy_ = threads_.size();
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  body_ = nullptr;
}

void ThreadPool::workerLoop(std::size_t worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    drain(worker);
    {
      std::lock_guard lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

}  // namespace intent::runtime
