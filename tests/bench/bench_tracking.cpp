// Tracking throughput. BM_LocalEstimation/T: one camera's particle filter (default 500
// particles) with T people detected every frame, one iteration = one frame. BM_KalmanBaseline/T
// is the same stream through the Kalman baseline, for the ratio.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "tracking/kalman_tracker.h"
#include "tracking/local_tracker.h"

namespace {

using intent::tracking::Detection;

// T people walking across a 30 m square at 1.3 m/s in seeded directions, 7 fps, 0.1 m noise.
std::vector<std::vector<Detection>> walkers(std::size_t people, int frames) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(0.0, 30.0), heading(0.0, 6.283185307179586);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<intent::Vec2> p(people), v(people);
  for (std::size_t i = 0; i < people; ++i) {
    p[i] = {pos(rng), pos(rng)};
    const double h = heading(rng);
    v[i] = {1.3 * std::cos(h), 1.3 * std::sin(h)};
  }
  std::vector<std::vector<Detection>> out(static_cast<std::size_t>(frames));
  for (auto& frame : out) {
    for (std::size_t i = 0; i < people; ++i) {
      p[i] += v[i] / 7.0;
      frame.push_back({0, {p[i].x + noise(rng), p[i].y + noise(rng)}, 1.0, {}, {}, {}});
    }
  }
  return out;
}

template <class Tracker>
void run(benchmark::State& state) {
  const auto people = static_cast<std::size_t>(state.range(0));
  const auto frames = walkers(people, 200);
  Tracker tracker;
  std::size_t f = 0;
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.update(t += 1.0 / 7.0, frames[f]));
    if (++f == frames.size()) {
      state.PauseTiming();
      tracker = Tracker();
      f = 0;
      state.ResumeTiming();
    }
  }
}

void BM_LocalEstimation(benchmark::State& s) { run<intent::tracking::LocalTracker>(s); }
void BM_KalmanBaseline(benchmark::State& s) { run<intent::tracking::KalmanTracker>(s); }

}  // namespace

BENCHMARK(BM_LocalEstimation)->Arg(5)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KalmanBaseline)->Arg(5)->Arg(30)->Unit(benchmark::kMicrosecond);
