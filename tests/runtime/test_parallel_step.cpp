#include <gtest/gtest.h>

#include "intent/runtime/thread_pool.h"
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

}  // namespace
}  // namespace intent
