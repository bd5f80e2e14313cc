// intent-sim: runs one of the standard HRVO crowd scenarios to the end and reports how it went.

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "intent/runtime/thread_pool.h"
#include "sim/run_summary.h"
#include "sim/scenarios.h"

namespace {

constexpr const char* kUsage =
    "usage: intent-sim --scenario swap|circle|lattice [--agents N] [--threads T]\n"
    "                  [--max-steps S] [--json]\n"
    "  --scenario   swap: two agents head on; circle: N agents to their antipodes;\n"
    "               lattice: N agents on a 4 m grid crossing the centre\n"
    "  --agents     number of agents for circle and lattice (default 100, 1..1000000)\n"
    "  --threads    worker threads (default 1; 0 = one per core)\n"
    "  --max-steps  stop after this many steps (default: 10x the longest straight walk + 1000)\n"
    "  --json       print one JSON object instead of text\n";

struct Options {
  intent::sim::Scenario scenario = intent::sim::Scenario::kCircle;
  std::size_t agents = 100;
  std::size_t threads = 1;
  std::optional<std::size_t> max_steps;
  bool json = false;
};

[[noreturn]] void usageError(const std::string& problem) {
  std::fprintf(stderr, "intent-sim: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

std::size_t parseCount(std::string_view flag, const char* text, std::size_t min, std::size_t max) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < static_cast<long long>(min) ||
      value > static_cast<long long>(max))
    usageError(std::string(flag) + " needs an integer in [" + std::to_string(min) + ", " +
               std::to_string(max) + "], got '" + text + "'");
  return static_cast<std::size_t>(value);
}

Options parseOptions(int argc, char** argv) {
  Options options;
  bool have_scenario = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) usageError(std::string(arg) + " needs a value");
      return argv[++i];
    };
    if (arg == "--scenario") {
      const char* name = value();
      const auto parsed = intent::sim::parseScenario(name);
      if (!parsed) usageError(std::string("unknown scenario '") + name + "'");
      options.scenario = *parsed;
      have_scenario = true;
    } else if (arg == "--agents") {
      options.agents = parseCount(arg, value(), 1, 1000000);
    } else if (arg == "--threads") {
      options.threads = parseCount(arg, value(), 0, 1024);
    } else if (arg == "--max-steps") {
      options.max_steps = parseCount(arg, value(), 1, 100000000);
    } else if (arg == "--json") {
      options.json = true;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else {
      usageError("unknown argument '" + std::string(arg) + "'");
    }
  }
  if (!have_scenario) usageError("--scenario is required");
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parseOptions(argc, argv);
  intent::motion::HrvoSimulator sim = intent::sim::makeScenario(options.scenario, options.agents);
  intent::runtime::ThreadPool pool(options.threads);
  const std::size_t budget = options.max_steps.value_or(intent::sim::defaultStepBudget(sim));

  const auto start = std::chrono::steady_clock::now();
  const intent::sim::RunSummary summary = intent::sim::runToEnd(sim, budget, pool);
  const double elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const double ms_per_step = summary.steps > 0 ? elapsed_ms / static_cast<double>(summary.steps) : 0.0;
  const std::string_view name = intent::sim::scenarioName(options.scenario);

  if (options.json) {
    std::printf(
        "{\"scenario\":\"%.*s\",\"agents\":%zu,\"threads\":%zu,\"steps\":%zu,"
        "\"simulated_s\":%.3f,\"all_reached\":%s,\"min_separation\":%.6f,\"sum_radii\":%.6f,"
        "\"min_clearance\":%.6f,\"boxed_in_decisions\":%zu,\"ms_per_step\":%.6f}\n",
        static_cast<int>(name.size()), name.data(), sim.agentCount(), pool.workerCount(),
        summary.steps, sim.time(), summary.all_reached ? "true" : "false",
        summary.worst.min_separation_m, summary.worst.sum_radii_m, summary.worst.min_clearance_m,
        summary.boxed_in_decisions, ms_per_step);
  } else {
    std::printf("scenario %.*s: %zu agents, %zu steps (%.1f s simulated) on %zu thread(s)\n",
                static_cast<int>(name.size()), name.data(), sim.agentCount(), summary.steps,
                sim.time(), pool.workerCount());
    std::printf("  all reached their goals: %s\n", summary.all_reached ? "yes" : "no");
    std::printf("  closest approach: %.3f m between centres (sum of radii %.3f m, clearance %.3f m)\n",
                summary.worst.min_separation_m, summary.worst.sum_radii_m,
                summary.worst.min_clearance_m);
    std::printf("  boxed-in decisions (no collision-free velocity): %zu\n",
                summary.boxed_in_decisions);
    std::printf("  %.3f ms per step\n", ms_per_step);
  }
  return 0;
}
