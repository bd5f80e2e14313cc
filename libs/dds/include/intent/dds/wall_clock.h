#pragma once
// Wall-clock nanoseconds (CLOCK_REALTIME): what DDS source timestamps and a belief's sent_ns
// use. The camera node that stamps sent_ns and intentd that measures the latency from it call
// this one function, so latencies across processes on one host compare like with like.

#include <time.h>

namespace intent::dds {

inline long long realtimeNs() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace intent::dds
