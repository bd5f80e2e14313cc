#pragma once
// The process's heap as glibc's allocator sees it, for /metrics: what is allocated and what is
// free but still held. When RSS grows, these tell a leak or a growing buffer (in use grows)
// from memory freed after a burst that the allocator keeps for reuse (free held grows).

#include <ostream>

namespace intent::server {

// Prometheus lines intent_heap_bytes{kind="in_use"|"free_held"|"mmapped"} and intent_heap_arenas
// (mallinfo2: walks every arena under its lock, microseconds; fine once per scrape).
void writeHeapMetrics(std::ostream& out);

}  // namespace intent::server
