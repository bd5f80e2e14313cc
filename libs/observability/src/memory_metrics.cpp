#include "intent/observability/memory_metrics.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

namespace intent::observability {

HeapTrimmer::HeapTrimmer(boost::asio::io_context& io, HeapTrimParams params) : params_(params), timer_(io) {}

void HeapTrimmer::start() { schedule(); }

void HeapTrimmer::stop() { timer_.cancel(); }

namespace {

// Resident bytes of this process (/proc/self/statm), 0 when it cannot be read.
std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0;
  return resident_pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace

void HeapTrimmer::schedule() {
  timer_.expires_after(params_.period);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;  // cancelled: the service is stopping
    // A trim releases the pages of free chunks but leaves them in the allocator's bins (free_held
    // does not fall): trimmed again only once free_held has grown by the threshold since.
    // And only once the burst is over (the heap in use and held steady over a period): a trim
    // during one (Cyclone reassembling oversized samples, say) takes the arenas' locks from the
    // threads allocating and has them fault the pages in again, slowing the burst down.
    const struct mallinfo2 m = mallinfo2();
    const std::size_t held = m.fordblks, in_use = m.uordblks + m.hblkhd;
    const auto moved = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
    const bool steady = moved(in_use, last_in_use_) < params_.free_held_threshold / 8 && held <= last_held_;
    last_in_use_ = in_use;
    last_held_ = held;
    baseline_ = std::min(baseline_, held);
    if (steady && held > baseline_ + params_.free_held_threshold) {
      const std::size_t before = residentBytes();
      malloc_trim(0);
      const std::size_t after = residentBytes();
      trims_.fetch_add(1);
      released_bytes_.fetch_add(before > after ? before - after : 0);
      baseline_ = held;
    }
    schedule();
  });
}

void writeHeapMetrics(std::ostream& out, const HeapTrimmer* trimmer) {
  const struct mallinfo2 m = mallinfo2();
  out << "# HELP intent_heap_bytes The C heap (glibc mallinfo2): in_use allocated (arena and mmapped blocks), "
         "free_held freed but kept by the allocator, mmapped in blocks of their own.\n"
         "# TYPE intent_heap_bytes gauge\n"
      << "intent_heap_bytes{kind=\"in_use\"} " << m.uordblks + m.hblkhd << '\n'
      << "intent_heap_bytes{kind=\"free_held\"} " << m.fordblks << '\n'
      << "intent_heap_bytes{kind=\"mmapped\"} " << m.hblkhd << '\n'
      << "# HELP intent_heap_arena_bytes Bytes the allocator took from the system for its arenas (not mmapped "
         "blocks).\n# TYPE intent_heap_arena_bytes gauge\n"
      << "intent_heap_arena_bytes " << m.arena << '\n';
  if (!trimmer) return;
  out << "# HELP intent_heap_trims_total Times the free heap held was over the threshold and given back "
         "(malloc_trim).\n# TYPE intent_heap_trims_total counter\n"
      << "intent_heap_trims_total " << trimmer->trims() << '\n'
      << "# HELP intent_heap_trimmed_bytes_total Resident bytes those trims gave back (RSS before - after).\n"
         "# TYPE intent_heap_trimmed_bytes_total counter\n"
      << "intent_heap_trimmed_bytes_total " << trimmer->releasedBytes() << '\n';
}

}  // namespace intent::observability
