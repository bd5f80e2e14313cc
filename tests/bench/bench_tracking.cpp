// Tracking throughput. BM_LocalEstimation/T: one camera's particle filter (default 500
// particles) with T people detected every frame, one iteration = one frame. BM_KalmanBaseline/T
// is the same stream through the Kalman baseline, for the ratio. BM_GlobalFusion/C/T: fusion
// alone, C cameras' beliefs of T people per tick (the beliefs precomputed by one local filter
// per camera). BM_SiteTick/C/T: a whole tick on one core, C local filters then fusion.

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "tracking/global_fusion.h"
#include "tracking/kalman_tracker.h"
#include "tracking/local_tracker.h"

namespace {

using intent::tracking::Detection;

// T people walking across a 30 m square at 1.3 m/s in seeded directions, 7 fps, 0.1 m noise.
std::vector<std::vector<Detection>> walkers(std::size_t people, int frames, int camera = 0) {
  std::mt19937_64 rng(7 + static_cast<std::uint64_t>(camera));
  std::uniform_real_distribution<double> pos(0.0, 30.0), heading(0.0, 6.283185307179586);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::vector<intent::Vec2> p(people), v(people);
  for (std::size_t i = 0; i < people; ++i) {
    p[i] = {pos(rng), pos(rng)};
    const double h = heading(rng);
    v[i] = {1.3 * std::cos(h), 1.3 * std::sin(h)};
  }
  // Every camera sees the same people; its foot points carry its own noise and a covariance
  // long along a direction of its own, as a real view's would.
  const double ray = 0.7 * camera;
  const intent::Covariance2 covariance{0.09 + 0.16 * std::cos(ray) * std::cos(ray),
                                       0.16 * std::cos(ray) * std::sin(ray),
                                       0.09 + 0.16 * std::sin(ray) * std::sin(ray)};
  std::vector<std::vector<Detection>> out(static_cast<std::size_t>(frames));
  for (auto& frame : out) {
    for (std::size_t i = 0; i < people; ++i) {
      p[i] += v[i] / 7.0;
      frame.push_back({camera, {p[i].x + noise(rng), p[i].y + noise(rng)}, 1.0, {}, {}, covariance});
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

struct Site {
  std::vector<std::vector<std::vector<Detection>>> detections;                       // [camera][frame]
  std::vector<std::vector<std::vector<intent::tracking::BeliefComponent>>> beliefs;  // [camera][frame]
};

Site site(std::size_t cameras, std::size_t people, int frames) {
  Site s;
  for (std::size_t c = 0; c < cameras; ++c) {
    s.detections.push_back(walkers(people, frames, static_cast<int>(c)));
    intent::tracking::LocalTracker local;
    auto& beliefs = s.beliefs.emplace_back();
    double t = 0.0;
    for (const auto& frame : s.detections.back()) {
      local.update(t += 1.0 / 7.0, frame);
      beliefs.emplace_back(local.belief().begin(), local.belief().end());
    }
  }
  return s;
}

void BM_GlobalFusion(benchmark::State& state) {
  const auto cameras = static_cast<std::size_t>(state.range(0)), people = static_cast<std::size_t>(state.range(1));
  const Site s = site(cameras, people, 100);
  intent::tracking::GlobalFusion fusion;
  std::size_t f = 0;
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 7.0;
    for (std::size_t c = 0; c < cameras; ++c) fusion.receive(static_cast<int>(c), t, s.beliefs[c][f]);
    benchmark::DoNotOptimize(fusion.update(t));
    if (++f == s.beliefs.front().size()) {
      state.PauseTiming();
      fusion = intent::tracking::GlobalFusion();
      f = 0;
      t = 0.0;
      state.ResumeTiming();
    }
  }
}

void BM_SiteTick(benchmark::State& state) {
  const auto cameras = static_cast<std::size_t>(state.range(0)), people = static_cast<std::size_t>(state.range(1));
  const Site s = site(cameras, people, 100);
  std::vector<intent::tracking::LocalTracker> local(cameras);
  intent::tracking::GlobalFusion fusion;
  std::size_t f = 0;
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0 / 7.0;
    for (std::size_t c = 0; c < cameras; ++c) {
      local[c].update(t, s.detections[c][f]);
      fusion.receive(static_cast<int>(c), t, local[c].belief());
    }
    benchmark::DoNotOptimize(fusion.update(t));
    if (++f == s.detections.front().size()) {
      state.PauseTiming();
      local.assign(cameras, intent::tracking::LocalTracker());
      fusion = intent::tracking::GlobalFusion();
      f = 0;
      t = 0.0;
      state.ResumeTiming();
    }
  }
}

}  // namespace

BENCHMARK(BM_LocalEstimation)->Arg(5)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KalmanBaseline)->Arg(5)->Arg(30)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GlobalFusion)->Args({3, 10})->Args({8, 30})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SiteTick)->Args({3, 10})->Args({8, 30})->Unit(benchmark::kMicrosecond);
