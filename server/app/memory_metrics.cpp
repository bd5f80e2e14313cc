#include "app/memory_metrics.h"

#include <malloc.h>

namespace intent::server {

void writeHeapMetrics(std::ostream& out) {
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
}

}  // namespace intent::server
