#include "intent/runtime/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <vector>

namespace intent::runtime {
namespace {

TEST(ThreadPool, RunsEveryIterationExactlyOnceWithDistinctWorkerBuffers) {
  ThreadPool pool(4);
  EXPECT_EQ(pool.workerCount(), 4u);
  for (std::size_t n : {0u, 1u, 3u, 100u, 10007u}) {
    std::vector<std::atomic<int>> hits(n);
    std::vector<std::atomic<int>> in_worker(pool.workerCount());
    pool.run(n, [&](std::size_t worker, std::size_t begin, std::size_t end) {
      ASSERT_LT(worker, pool.workerCount());
      EXPECT_EQ(in_worker[worker].fetch_add(1), 0) << "two bodies share worker " << worker;
      for (std::size_t i = begin; i < end; ++i) hits[i].fetch_add(1);
      in_worker[worker].fetch_sub(1);
    });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
  }
}

TEST(ThreadPool, ManyRunsInARow) {
  ThreadPool pool(3);
  std::atomic<long> total{0};
  for (int r = 0; r < 500; ++r)
    pool.run(64, [&](std::size_t, std::size_t b, std::size_t e) { total += static_cast<long>(e - b); });
  EXPECT_EQ(total.load(), 500 * 64);
}

}  // namespace
}  // namespace intent::runtime
