#pragma once
// A fixed set of worker threads that runs ParallelFor bodies: the executor the server, the
// simulator CLI and the benchmarks hand to core algorithms. The calling thread works too.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

#include "common/parallel_for.h"

namespace intent::runtime {

class ThreadPool final : public ParallelFor {
 public:
  // workers == 0 means one per hardware thread.
  explicit ThreadPool(std::size_t workers = 0);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t workerCount() const override { return threads_.size() + 1; }
  // Iterations are handed out in chunks from a shared counter, so uneven work balances itself.
  void run(std::size_t iterations, const Body& body) override;

 private:
  void workerLoop(std::size_t worker);
  void drain(std::size_t worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::size_t generation_ = 0;  // bumped per run(); workers wait for a new one
  std::size_t joined_ = 0;      // workers that took part in the current run and are still in it
  bool open_ = false;           // the current run still takes workers (the caller has not finished)
  bool stopping_ = false;

  const Body* body_ = nullptr;
  std::size_t iterations_ = 0;
  std::size_t chunk_ = 1;
  std::atomic<std::size_t> next_{0};
};

}  // namespace intent::runtime
