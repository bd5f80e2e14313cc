// HeapTrimmer (libs/observability memory_metrics.h): memory freed after a burst and held by the
// allocator is given back once it has grown past the threshold and the burst is over, and not
// trimmed again for nothing; /metrics' heap lines say what the allocator holds.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>

#include "intent/observability/memory_metrics.h"

namespace {

using namespace intent::observability;

// 64 MiB in 64 KiB blocks (below the mmap threshold: from the arena), touched so that they are
// resident, then 15 of every 16 freed: the ones kept alive between them (returned) hold the heap
// apart, so that the allocator cannot give the free ones back on its own.
std::vector<std::unique_ptr<char[]>> burst() {
  constexpr std::size_t kBlock = 64 << 10;
  std::vector<std::unique_ptr<char[]>> blocks(1024);
  for (auto& b : blocks) {
    b.reset(new char[kBlock]);
    for (std::size_t k = 0; k < kBlock; k += 4096) b[k] = 1;
  }
  std::vector<std::unique_ptr<char[]>> kept;
  for (std::size_t i = 0; i < blocks.size(); i += 16) kept.push_back(std::move(blocks[i]));
  return kept;  // the others freed here
}

// n periods of the trimmer: each run_one() blocks until its timer's handler has run.
void periods(boost::asio::io_context& io, int n) {
  for (int i = 0; i < n; ++i) io.run_one();
}

TEST(HeapTrimmer, GivesBackWhatABurstLeftAndOnlyOnce) {
  boost::asio::io_context io;
  HeapTrimmer trimmer(io, {std::chrono::milliseconds(20), std::size_t{32} << 20});
  trimmer.start();
  periods(io, 2);  // the baseline: nothing to give back yet
  EXPECT_EQ(trimmer.trims(), 0u);
  const auto kept = burst();
  std::ostringstream metrics;
  writeHeapMetrics(metrics, &trimmer);
  EXPECT_NE(metrics.str().find("intent_heap_bytes{kind=\"free_held\"}"), std::string::npos);
  periods(io, 1);  // the burst seen: not trimmed while the heap is still moving
  EXPECT_EQ(trimmer.trims(), 0u);
  periods(io, 1);  // steady for a period: given back
  EXPECT_EQ(trimmer.trims(), 1u);
  EXPECT_GT(trimmer.releasedBytes(), std::uint64_t{32} << 20) << "RSS should fall by most of the 60 MiB freed";
  periods(io, 3);  // the free memory is still in the bins: no new trim
  EXPECT_EQ(trimmer.trims(), 1u);
  trimmer.stop();
  std::ostringstream after;
  writeHeapMetrics(after, &trimmer);
  EXPECT_NE(after.str().find("intent_heap_trims_total 1\n"), std::string::npos) << after.str();
}

}  // namespace
