// How much of the CPU the machine itself takes away: busy-loops on every core for a few seconds
// and reports the gaps (> 1 ms) between consecutive clock reads. On a dedicated machine there
// are almost none; on a shared VM the host's preemptions show up here and bound any tail
// latency a benchmark can measure.
//   intent-stall-probe [SECONDS]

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
  }
}
