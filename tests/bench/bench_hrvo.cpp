// HRVO step throughput. One iteration = one step of the whole crowd. The crowd cycles through
// the first 200 steps of its scenario and is rebuilt outside the timed region, so every
// iteration sees the same mix of sparse and converging agents.
//
// Counters: agent_steps/s (items per second); ns_per_agent_step is the figure to compare.

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <vector>

#include "intent/runtime/thread_pool.h"
#include "sim/scenarios.h"

namespace {

using intent::motion::HrvoSimulator;
using intent::motion::SelectionMethod;
using intent::sim::Scenario;

constexpr int kCycleSteps = 200;

HrvoSimulator makeCrowd(Scenario scenario, std::size_t agents, SelectionMethod method) {
  HrvoSimulator base = intent::sim::makeScenario(scenario, agents);
  HrvoSimulator sim({base.timeStep(), method});
  for (const auto& a : base.agents()) sim.addAgent(a);
  return sim;
}

enum class Threads { kOne, kAllCores };

void runSteps(benchmark::State& state, Scenario scenario, SelectionMethod method, Threads threads) {
  intent::SerialFor serial;
  std::optional<intent::runtime::ThreadPool> pool;
  if (threads == Threads::kAllCores) pool.emplace(0);
  intent::ParallelFor& executor = pool ? static_cast<intent::ParallelFor&>(*pool) : serial;
  const auto agents = static_cast<std::size_t>(state.range(0));
  HrvoSimulator sim = makeCrowd(scenario, agents, method);
  int steps = 0;
  for (auto _ : state) {
    if (steps == kCycleSteps) {
      state.PauseTiming();
      sim = makeCrowd(scenario, agents, method);
      steps = 0;
      state.ResumeTiming();
    }
    sim.step(executor);
    ++steps;
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(agents));
  state.counters["ns_per_agent_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(agents) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["threads"] = static_cast<double>(executor.workerCount());
}

void BM_HrvoStep(benchmark::State& s) { runSteps(s, Scenario::kCircle, SelectionMethod::kFast, Threads::kOne); }
void BM_HrvoStepParallel(benchmark::State& s) {
  runSteps(s, Scenario::kCircle, SelectionMethod::kFast, Threads::kAllCores);
}
void BM_HrvoDense(benchmark::State& s) { runSteps(s, Scenario::kLattice, SelectionMethod::kFast, Threads::kOne); }
// Baselines for the ratios: the same steps with the reference candidate search (every candidate
// built and stored, sorted by distance, tested in order), as public HRVO implementations choose.
void BM_HrvoStepExhaustive(benchmark::State& s) {
  runSteps(s, Scenario::kCircle, SelectionMethod::kExhaustive, Threads::kOne);
}
void BM_HrvoDenseExhaustive(benchmark::State& s) {
  runSteps(s, Scenario::kLattice, SelectionMethod::kExhaustive, Threads::kOne);
}

// The counterfactual query as goal inference will use it: one agent in a converging circle
// crowd, G goals, neighbourhood shared by all goals.
void BM_CounterfactualGoals(benchmark::State& state) {
  const auto goal_count = static_cast<std::size_t>(state.range(0));
  HrvoSimulator sim = intent::sim::makeCircle(1000);
  for (int s = 0; s < 150; ++s) sim.step();
  const intent::motion::GoalDirectedWorld owned(sim.agents(), sim.walls(), sim.timeStep());
  const intent::motion::WorldView& world = owned.view();
  std::vector<intent::Vec2> goals;
  for (std::size_t g = 0; g < goal_count; ++g)
    goals.push_back({-50.0 + static_cast<double>(g % 10) * 10.0, -25.0 + static_cast<double>(g / 10) * 5.0});
  std::vector<intent::motion::Decision> out(goal_count);
  intent::motion::DecisionScratch scratch;
  std::size_t agent = 0;
  for (auto _ : state) {
    intent::motion::decideForGoals(world, agent, goals, out, scratch);
    benchmark::DoNotOptimize(out.data());
    agent = (agent + 1) % sim.agentCount();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(goal_count));
}

}  // namespace

BENCHMARK(BM_HrvoStep)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HrvoStepExhaustive)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HrvoStepParallel)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_HrvoDense)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HrvoDenseExhaustive)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CounterfactualGoals)->Arg(1)->Arg(100)->Unit(benchmark::kMicrosecond);
