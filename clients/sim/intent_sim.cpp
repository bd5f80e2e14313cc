// intent-sim: runs one of the standard HRVO crowd scenarios to the end and reports how it went.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "intent/cli/cli.h"
#include "intent/runtime/thread_pool.h"
#include "sim/run_summary.h"
#include "sim/scenarios.h"

namespace {

struct Options {
  intent::sim::Scenario scenario = intent::sim::Scenario::kCircle;
  std::size_t agents = 100;
  std::size_t threads = 1;
  std::optional<std::size_t> max_steps;
  bool json = false;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::string scenario;
  CLI::App app{"intent-sim: runs one of the standard HRVO crowd scenarios to the end and reports how it went.",
               "intent-sim"};
  app.add_option("--scenario", scenario,
                 "swap: two agents head on; circle: N agents to their antipodes; lattice: N agents on a 4 m grid "
                 "crossing the centre")
      ->required()
      ->check(CLI::IsMember({"swap", "circle", "lattice"}));
  app.add_option("--agents", options.agents, "number of agents for circle and lattice")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  app.add_option("--threads", options.threads, "worker threads (0 = one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  app.add_option("--max-steps", options.max_steps,
                 "stop after this many steps (default: 10x the longest straight "
                 "walk + 1000)")
      ->check(CLI::Range(1, 100000000));
  app.add_flag("--json", options.json, "print one JSON object instead of text");
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  options.scenario = *intent::sim::parseScenario(scenario);  // IsMember let only known names through
  intent::motion::HrvoSimulator sim = intent::sim::makeScenario(options.scenario, options.agents);
  intent::runtime::ThreadPool pool(options.threads);
  const std::size_t budget = options.max_steps.value_or(intent::sim::defaultStepBudget(sim));

  const auto start = std::chrono::steady_clock::now();
  const intent::sim::RunSummary summary = intent::sim::runToEnd(sim, budget, pool);
  const double elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const double ms_per_step = summary.steps > 0 ? elapsed_ms / static_cast<double>(summary.steps) : 0.0;
  const std::string_view name = intent::sim::scenarioName(options.scenario);

  if (options.json) {
    std::printf(
        "{\"scenario\":\"%.*s\",\"agents\":%zu,\"threads\":%zu,\"steps\":%zu,"
        "\"simulated_s\":%.3f,\"all_reached\":%s,\"min_separation\":%.6f,\"sum_radii\":%.6f,"
        "\"min_clearance\":%.6f,\"boxed_in_decisions\":%zu,\"ms_per_step\":%.6f}\n",
        static_cast<int>(name.size()), name.data(), sim.agentCount(), pool.workerCount(), summary.steps, sim.time(),
        summary.all_reached ? "true" : "false", summary.worst.min_separation_m, summary.worst.sum_radii_m,
        summary.worst.min_clearance_m, summary.boxed_in_decisions, ms_per_step);
  } else {
    std::printf("scenario %.*s: %zu agents, %zu steps (%.1f s simulated) on %zu thread(s)\n",
                static_cast<int>(name.size()), name.data(), sim.agentCount(), summary.steps, sim.time(),
                pool.workerCount());
    std::printf("  all reached their goals: %s\n", summary.all_reached ? "yes" : "no");
    std::printf("  closest approach: %.3f m between centres (sum of radii %.3f m, clearance %.3f m)\n",
                summary.worst.min_separation_m, summary.worst.sum_radii_m, summary.worst.min_clearance_m);
    std::printf("  boxed-in decisions (no collision-free velocity): %zu\n", summary.boxed_in_decisions);
    std::printf("  %.3f ms per step\n", ms_per_step);
  }
  return 0;
}
