#include "paths_eval.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/goal_evaluation.h"
#include "eval/goal_fit.h"
#include "eval/path_evaluation.h"
#include "goal_scenes.h"
#include "inference/goal_discovery.h"
#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

constexpr const char* kPathsUsage =
    "usage: intent-eval paths --data DIR [--protocol leave-one-scene-out|as-is] [--params P.json] [--json]\n"
    "  8 observed and 12 predicted samples at 2.5 fps (sgan_all_data), every window of every person.\n"
    "  constant_velocity_all: constant velocity on every window (the published protocol).\n"
    "  The comparison (constant_velocity, most_likely_goal, posterior_weighted) is on the people of\n"
    "  each recording's second half: its goals are discovered from the endpoints of the first half.\n"
    "  leave-one-scene-out (the default): the product's parameters for a scene are fitted\n"
    "  (intent-eval fit's objective) on the four other scenes; as-is: --params or the defaults.\n";

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "intent-eval: %s\n%s", problem.c_str(), kPathsUsage);
  std::exit(2);
}

json errorsJson(const eval::PathErrors& e) { return {{"ade", e.ade()}, {"fde", e.fde()}, {"windows", e.windows}}; }

}  // namespace

int runPaths(int argc, char** argv) {
  std::optional<std::string> data_dir, params_file, protocol;
  bool as_json = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--data") data_dir = value();
    else if (arg == "--params") params_file = value();
    else if (arg == "--protocol") protocol = value();
    else if (arg == "--json") as_json = true;
    else if (arg == "--help" || arg == "-h") {
      std::fputs(kPathsUsage, stdout);
      return 0;
    } else usage("unknown argument '" + arg + "'");
  }
  if (!data_dir) usage("paths needs --data DIR");
  if (!std::filesystem::is_directory(*data_dir)) usage("no such folder: " + *data_dir);
  if (protocol && *protocol != "leave-one-scene-out" && *protocol != "as-is")
    usage("unknown protocol '" + *protocol + "' (leave-one-scene-out or as-is)");
  const std::string chosen = protocol ? *protocol : (params_file ? "as-is" : "leave-one-scene-out");
  if (chosen == "leave-one-scene-out" && params_file) usage("--params goes with --protocol as-is");

  std::vector<PathScene> scenes;
  std::vector<GoalScene> goal_scenes;
  inference::InferenceParams product;
  try {
    scenes = ethUcyPathScenes(*data_dir);
    if (chosen == "leave-one-scene-out") goal_scenes = ethUcyGoalScenes(*data_dir);
    if (params_file) product = data::readInferenceParams(*params_file).params;
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  const auto started = std::chrono::steady_clock::now();
  json out;
  out["protocol"] = chosen;
  const char* names[] = {"constant_velocity_all", "constant_velocity", "most_likely_goal", "posterior_weighted"};
  std::map<std::string, double> ade_sum, fde_sum;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    inference::InferenceParams used = product;
    if (chosen == "leave-one-scene-out") {
      std::vector<eval::FitScene> training;
      for (const GoalScene& g : goal_scenes)
        if (g.name != scenes[s].name) training.push_back({g.name, &g.samples, &g.goals, &g.scored});
      used = eval::fitInferenceParams(training, {}, eval::fitStart()).params;
    }
    eval::PathResult all, comparison;
    std::size_t goals = 0;
    for (const auto& recording : scenes[s].recordings) {
      const eval::PathResult every = eval::evaluatePaths(recording, {}, used);
      all.constant_velocity.merge(every.constant_velocity);
      const auto split = eval::splitForDiscovery(recording);
      const auto found = inference::discoverGoals(split.endpoints);
      goals += found.size();
      eval::PathEvalParams half;
      half.scored_ids = split.evaluate;
      const eval::PathResult r = eval::evaluatePaths(recording, found, used, half);
      comparison.constant_velocity.merge(r.constant_velocity);
      comparison.most_likely_goal.merge(r.most_likely_goal);
      comparison.posterior_weighted.merge(r.posterior_weighted);
    }
    const eval::PathErrors* by_name[] = {&all.constant_velocity, &comparison.constant_velocity,
                                         &comparison.most_likely_goal, &comparison.posterior_weighted};
    json& block = out["scenes"][scenes[s].name];
    for (std::size_t m = 0; m < 4; ++m) {
      block[names[m]] = errorsJson(*by_name[m]);
      ade_sum[names[m]] += by_name[m]->ade();
      fde_sum[names[m]] += by_name[m]->fde();
    }
    block["goals"] = goals;
    block["params"] = data::inferenceParamsJson(used);
  }
  for (const char* m : names)
    out["methods"][m] = {{"ade", ade_sum[m] / static_cast<double>(scenes.size())},
                         {"fde", fde_sum[m] / static_cast<double>(scenes.size())}};
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (as_json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("protocol: %s; ADE / FDE in metres (8 observed, 12 predicted at 2.5 fps)\n", chosen.c_str());
  std::printf("  %-10s", "scene");
  for (const char* m : names) std::printf("  %-24s", m);
  std::printf("\n");
  for (const auto& scene : scenes) {
    std::printf("  %-10s", scene.name.c_str());
    for (const char* m : names) {
      const json& e = out["scenes"][scene.name][m];
      std::printf("  %5.3f / %5.3f (%6zu)     ", e["ade"].get<double>(), e["fde"].get<double>(), e["windows"].get<std::size_t>());
    }
    std::printf("\n");
  }
  std::printf("  %-10s", "mean");
  for (const char* m : names)
    std::printf("  %5.3f / %5.3f              ", out["methods"][m]["ade"].get<double>(), out["methods"][m]["fde"].get<double>());
  std::printf("\n(%.1f s)\n", out["seconds"].get<double>());
  return 0;
}

}  // namespace intent::eval_cli
