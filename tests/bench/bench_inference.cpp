// Goal inference throughput. One iteration = one update of every agent against every goal.
// The crowd: A people at 0.25 per m^2 (a busy concourse), each walking at 1.3 m/s toward one of
// G goals spread over and around the square (seeded).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "inference/goal_inference.h"

namespace {

using intent::Vec2;
using intent::inference::CounterfactualMethod;
using intent::inference::GoalInference;
using intent::inference::ObservedAgent;

struct Crowd {
  std::vector<intent::inference::Goal> goals;
  std::vector<ObservedAgent> agents;
};

Crowd makeCrowd(std::size_t agent_count, std::size_t goal_count) {
  // A jittered 2 m grid (0.25 people per m^2, nobody overlapping), everyone walking toward one
  // of the goals: crossing flows, as on a concourse.
  const auto per_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(agent_count))));
  const double spacing = 2.0, side = spacing * static_cast<double>(per_row);
  std::mt19937_64 rng(2015);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5), pos(-0.2 * side, 1.2 * side);
  std::uniform_int_distribution<std::size_t> pick(0, goal_count - 1);
  Crowd c;
  for (std::size_t g = 0; g < goal_count; ++g) c.goals.push_back({static_cast<int>(g), "", {pos(rng), pos(rng)}, 0.5});
  for (std::size_t i = 0; i < agent_count; ++i) {
    const std::size_t row = i / per_row, column = i % per_row;  // a grid, row by row
    const Vec2 p{spacing * (static_cast<double>(column) + jitter(rng)),
                 spacing * (static_cast<double>(row) + jitter(rng))};
    const Vec2 v = intent::normalized(c.goals[pick(rng)].position - p) * 1.3;
    c.agents.push_back({i, p, v});
  }
  return c;
}

// The parameters intent-eval fit finds on the five ETH/UCY scenes
// (server/sites/eth_ucy_inference_params.json): companions and a time horizon change which
// neighbours each decision sees, the horizon per cone groups the goals by the neighbours
// their straight walks meet (one decision per group), the robust likelihood adds a second
// Gaussian per goal; the site learns as it runs (each update records where everyone walks and
// weighs the belief with the route share).
intent::inference::InferenceParams fittedParams() {
  intent::inference::InferenceParams p;
  p.fit_velocity_noise = false;
  p.fixed_velocity_sigma_mps = 1.0;
  p.evidence_time_s = 0.4;
  p.outlier_weight = 0.3;
  p.goal_switch_rate_per_s = 0.1;
  p.obstacle_horizon_s = 1.0;
  p.cone_horizon_s = 1.0;
  p.companion_distance_m = 1.5;
  p.preferred_speed_from_observed = true;
  p.learn_from_tracks = true;
  p.route_weight = 1.0;
  return p;
}

void runUpdates(benchmark::State& state, CounterfactualMethod method, bool fitted = false) {
  const auto agents = static_cast<std::size_t>(state.range(0));
  const auto goals = static_cast<std::size_t>(state.range(1));
  Crowd crowd = makeCrowd(agents, goals);
  intent::inference::InferenceParams params = fitted ? fittedParams() : intent::inference::InferenceParams{};
  params.method = method;
  GoalInference inference(crowd.goals, params);
  double t = 0.0;
  inference.update(t, crowd.agents);
  for (auto _ : state) {
    for (auto& a : crowd.agents) a.position += a.velocity * 0.1;
    inference.update(t += 0.1, crowd.agents);
    benchmark::DoNotOptimize(inference.beliefs().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(agents * goals));
  state.counters["ns_per_agent_goal"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(agents * goals) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_GoalInference(benchmark::State& s) { runUpdates(s, CounterfactualMethod::kSharedNeighbourhood); }
// The same with the fitted parameters intentd serves with --inference-params.
void BM_GoalInferenceFitted(benchmark::State& s) { runUpdates(s, CounterfactualMethod::kSharedNeighbourhood, true); }
// Baseline: the paper's literal algorithm, a copy of the crowd stepped per agent and goal.
void BM_GoalInferenceNaive(benchmark::State& s) { runUpdates(s, CounterfactualMethod::kCopySimulation); }

}  // namespace

BENCHMARK(BM_GoalInference)
    ->Args({5, 3})
    ->Args({20, 3})
    ->Args({100, 10})
    ->Args({100, 100})
    ->Args({1000, 10})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GoalInferenceFitted)
    ->Args({5, 3})
    ->Args({100, 10})
    ->Args({100, 100})
    ->Args({1000, 10})
    ->Unit(benchmark::kMicrosecond);
// 1000 x 10 would take about 15 s per update: left out.
BENCHMARK(BM_GoalInferenceNaive)
    ->Args({5, 3})
    ->Args({20, 3})
    ->Args({100, 10})
    ->Args({100, 100})
    ->Unit(benchmark::kMicrosecond);
