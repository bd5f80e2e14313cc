#include <gtest/gtest.h>

#include <random>

#include "intent/runtime/thread_pool.h"
#include "motion/kd_tree.h"
#include "sim/scenarios.h"

namespace intent {
namespace {

TEST(ParallelStep, GivesBitwiseTheSameCrowdAsTheSerialStep) {
  for (auto scenario : {sim::Scenario::kCircle, sim::Scenario::kLattice}) {
    motion::HrvoSimulator serial = sim::makeScenario(scenario, 300);
    motion::HrvoSimulator parallel = serial;
    runtime::ThreadPool pool(4);
    for (int s = 0; s < 150; ++s) {
      serial.step();
      parallel.step(pool);
    }
    for (std::size_t i = 0; i < serial.agentCount(); ++i) {
      ASSERT_EQ(parallel.agent(i).position, serial.agent(i).position) << i;
      ASSERT_EQ(parallel.agent(i).velocity, serial.agent(i).velocity) << i;
    }
  }
}

// The tree whose lower subtrees are built on workers answers every query as the serial one,
// neighbour for neighbour, with points on a lattice (many equal coordinates) and at random.
TEST(ParallelStep, KdTreeBuiltOnWorkersAnswersAsTheSerialOne) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> coord(-30.0, 30.0);
  for (const std::size_t n : {5u, 9u, 40u, 1000u}) {
    std::vector<Vec2> points;
    for (std::size_t i = 0; i < n; ++i)
      points.push_back(i % 3 == 0 ? Vec2{static_cast<double>(i % 7), static_cast<double>(i % 5)}
                                  : Vec2{coord(rng), coord(rng)});
    const motion::KdTree serial(points);
    for (const std::size_t workers : {2u, 3u}) {
      runtime::ThreadPool pool(workers);
      const motion::KdTree parallel(points, pool);
      std::vector<motion::NeighbourHit> a, b;
      for (std::size_t q = 0; q < n; ++q) {
        serial.nearest(points[q], q, 6.0, 10, a);
        parallel.nearest(points[q], q, 6.0, 10, b);
        ASSERT_EQ(a.size(), b.size()) << n << " points, query " << q;
        for (std::size_t k = 0; k < a.size(); ++k) {
          ASSERT_EQ(a[k].index, b[k].index) << n << " points, query " << q;
          ASSERT_EQ(a[k].distance_sq, b[k].distance_sq);
        }
      }
    }
  }
}

}  // namespace
}  // namespace intent
