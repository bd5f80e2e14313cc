// How much of the CPU the machine itself takes away: busy-loops on every core for a few seconds
// and reports the gaps (> 1 ms) between consecutive clock reads. On a dedicated machine there
// are almost none; on a shared VM the host's preemptions show up here and bound any tail
// latency a benchmark can measure.
//   intent-stall-probe [SECONDS]
// It also prints the share of time at which work that becomes ready waits more than 5 and
// 10 ms: over 1 %, no p99 below that bound is measurable on the machine.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 8.0;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<double>> gaps(threads);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const auto end = Clock::now() + std::chrono::duration<double>(seconds);
      auto last = Clock::now();
      for (auto now = last; now < end; now = Clock::now()) {
        const double gap_ms = std::chrono::duration<double, std::milli>(now - last).count();
        if (gap_ms > 1.0) gaps[t].push_back(gap_ms);
        last = now;
      }
    });
  for (auto& t : pool) t.join();
  for (unsigned t = 0; t < threads; ++t) {
    auto& g = gaps[t];
    std::sort(g.begin(), g.end());
    double total = 0.0;
    for (double v : g) total += v;
    std::printf("core %u: %zu stalls over 1 ms, %.0f ms of %.0f ms lost, longest %.1f ms\n", t, g.size(), total,
                seconds * 1000.0, g.empty() ? 0.0 : g.back());
    // Work that becomes ready at a random instant inside a stall of length L waits out what is
    // left of it: more than B ms for L - B of those L ms. Summed over the stalls, that is the
    // share of instants at which anything (a request, a message) waits more than B ms, so a
    // p99 under B ms cannot be measured here when the share is over 1 %.
    for (const double bound_ms : {5.0, 10.0}) {
      double waiting = 0.0;
      for (double v : g) waiting += std::max(0.0, v - bound_ms);
      std::printf("core %u: %.2f %% of the time a task ready then waits more than %.0f ms\n", t,
                  100.0 * waiting / (seconds * 1000.0), bound_ms);
    }
  }
}
