#pragma once
// The process's heap as glibc's allocator sees it, for /metrics, and the trim that gives freed
// memory back. When RSS grows, in_use tells a leak or a growing buffer (it grows) from memory
// freed after a burst that the allocator keeps for reuse (free_held grows). Measured: ten
// oversized DDS beliefs (intent-dds-probe hostile --kind million, a million components each,
// which Cyclone reassembles and then drops) took intentd from 58 to 200 MB RSS with in_use
// unchanged at 8.5 MB and 159 MB free but held, for good without a trim.

#include <utility>  // before Asio (Boost 1.74 + g++ 12, C++20)

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

namespace intent::observability {

struct HeapTrimParams {
  std::chrono::milliseconds period{5000};                   // how often the free heap is looked at
  std::size_t free_held_threshold = std::size_t{32} << 20;  // bytes of growth that trigger malloc_trim(0)
};

// Every period, on one of the io_context's threads: when the free heap the allocator holds has
// grown by more than the threshold since the last trim and the heap has been steady for a
// period (the burst is over), malloc_trim(0) returns the free pages to the system (inside
// arenas too). Below it nothing is done: the allocator's own reuse of a
// little free memory is cheaper than giving it back and faulting it in again.
class HeapTrimmer {
 public:
  HeapTrimmer(boost::asio::io_context& io, HeapTrimParams params = {});
  void start();
  void stop();  // idempotent

  std::uint64_t trims() const { return trims_.load(); }
  std::uint64_t releasedBytes() const { return released_bytes_.load(); }  // free_held before - after

 private:
  void schedule();
  HeapTrimParams params_;
  boost::asio::steady_timer timer_;
  std::size_t baseline_ =
      std::numeric_limits<std::size_t>::max();   // free_held at the last trim, or its least since (timer only)
  std::size_t last_in_use_ = 0, last_held_ = 0;  // at the previous period (timer only)
  std::atomic<std::uint64_t> trims_{0}, released_bytes_{0};
};

// Prometheus lines intent_heap_bytes{kind="in_use"|"free_held"|"mmapped"}, intent_heap_arena_bytes
// and, with a trimmer, intent_heap_trims_total and intent_heap_trimmed_bytes_total (mallinfo2:
// walks every arena under its lock, microseconds; fine once per scrape).
void writeHeapMetrics(std::ostream& out, const HeapTrimmer* trimmer = nullptr);

}  // namespace intent::observability
