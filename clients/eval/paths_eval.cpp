#include "paths_eval.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/goal_evaluation.h"
#include "eval/goal_fit.h"
#include "eval/path_evaluation.h"
#include "goal_scenes.h"
#include "inference/goal_discovery.h"
#include "intent/cli/cli.h"
#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

constexpr const char* kPathsFooter =
    "  8 observed and 12 predicted samples at 2.5 fps (sgan_all_data), every window of every person.\n"
    "  --windows full (the default): windows of 20 consecutive samples of a person (Social-GAN's).\n"
    "  --windows partial: also a track's last windows, holding 2 to 11 future samples, scored on the\n"
    "  future samples they hold (Schoeller et al.'s evaluation; reproduces their 0.39 / 0.83 m).\n"
    "  constant_velocity_all: constant velocity on every window of every person.\n"
    "  The comparison (constant_velocity, most_likely_goal, posterior_weighted) is on the people of\n"
    "  each recording's second half: its goals are discovered from the endpoints of the first half.\n"
    "  leave-one-scene-out (the default): the product's parameters for a scene are fitted\n"
    "  (intent-eval fit's objective) on the four other scenes; as-is: --params or the defaults.";

constexpr const char* kMethods[] = {"constant_velocity_all", "constant_velocity", "most_likely_goal",
                                    "posterior_weighted"};

json errorsJson(const eval::PathErrors& e) { return {{"ade", e.ade()}, {"fde", e.fde()}, {"windows", e.windows}}; }

// One scene's four methods' errors into block (and the sums over scenes), with parameters `used`.
void scorePathScene(const PathScene& scene, const inference::InferenceParams& used, eval::WindowRule rule, json& block,
                    std::map<std::string, double>& ade_sum, std::map<std::string, double>& fde_sum) {
  eval::PathResult all, comparison;
  std::size_t goals = 0;
  eval::PathEvalParams windows;
  windows.windows = rule;
  for (const auto& recording : scene.recordings) {
    const eval::PathResult every = eval::evaluatePaths(recording, {}, used, windows);
    all.constant_velocity.merge(every.constant_velocity);
    const auto split = eval::splitForDiscovery(recording);
    const auto found = inference::discoverGoals(split.endpoints);
    goals += found.size();
    eval::PathEvalParams half = windows;
    half.scored_ids = split.evaluate;
    const eval::PathResult r = eval::evaluatePaths(recording, found, used, half);
    comparison.constant_velocity.merge(r.constant_velocity);
    comparison.most_likely_goal.merge(r.most_likely_goal);
    comparison.posterior_weighted.merge(r.posterior_weighted);
  }
  const eval::PathErrors* by_name[] = {&all.constant_velocity, &comparison.constant_velocity,
                                       &comparison.most_likely_goal, &comparison.posterior_weighted};
  for (std::size_t m = 0; m < 4; ++m) {
    block[kMethods[m]] = errorsJson(*by_name[m]);
    ade_sum[kMethods[m]] += by_name[m]->ade();
    fde_sum[kMethods[m]] += by_name[m]->fde();
  }
  block["goals"] = goals;
  block["params"] = data::inferenceParamsJson(used);
}

void printPathsText(const std::string& chosen, const std::string& windows, const std::vector<PathScene>& scenes,
                    const json& out) {
  std::printf("protocol: %s, %s windows; ADE / FDE in metres (8 observed, 12 predicted at 2.5 fps)\n", chosen.c_str(),
              windows.c_str());
  std::printf("  %-10s", "scene");
  for (const char* m : kMethods) std::printf("  %-24s", m);
  std::printf("\n");
  for (const auto& scene : scenes) {
    std::printf("  %-10s", scene.name.c_str());
    for (const char* m : kMethods) {
      const json& e = out["scenes"][scene.name][m];
      std::printf("  %5.3f / %5.3f (%6zu)     ", e["ade"].get<double>(), e["fde"].get<double>(),
                  e["windows"].get<std::size_t>());
    }
    std::printf("\n");
  }
  std::printf("  %-10s", "mean");
  for (const char* m : kMethods)
    std::printf("  %5.3f / %5.3f              ", out["methods"][m]["ade"].get<double>(),
                out["methods"][m]["fde"].get<double>());
  std::printf("\n(%.1f s)\n", out["seconds"].get<double>());
}

}  // namespace

CLI::App* addPathsCommand(CLI::App& app, PathsOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("paths", "the trajectory-forecasting benchmark (ADE / FDE) on the five ETH/UCY scenes");
  o.command = cmd;
  cmd->footer(kPathsFooter);
  cmd->add_option("--data", o.data_dir, "the ETH/UCY folder (../shared/data/eth_ucy)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--protocol", o.protocol, "leave-one-scene-out (the default) or as-is")
      ->check(CLI::IsMember({"leave-one-scene-out", "as-is"}));
  cmd->add_option("--params", o.params_file, "fitted parameters (intent-eval fit --out); implies --protocol as-is")
      ->check(cli::nonEmpty());
  cmd->add_option("--windows", o.windows, "full (the default) or partial (see below)")
      ->check(CLI::IsMember({"full", "partial"}));
  cmd->add_flag("--json", o.as_json, "one JSON object instead of tables");
  return cmd;
}

int runPaths(const PathsOptions& o) {
  const bool params_given = o.given("--params");
  const std::string chosen = o.given("--protocol") ? o.protocol : (params_given ? "as-is" : "leave-one-scene-out");
  if (chosen == "leave-one-scene-out" && params_given)
    return cli::refuse("intent-eval", "--params goes with --protocol as-is");

  std::vector<PathScene> scenes;
  std::vector<GoalScene> goal_scenes;
  inference::InferenceParams product;
  try {
    scenes = ethUcyPathScenes(o.data_dir);
    if (chosen == "leave-one-scene-out") goal_scenes = ethUcyGoalScenes(o.data_dir);
    if (params_given) product = data::readInferenceParams(o.params_file).params;
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  const auto started = std::chrono::steady_clock::now();
  json out;
  out["protocol"] = chosen;
  out["windows"] = o.windows;
  const eval::WindowRule rule = o.windows == "partial" ? eval::WindowRule::kPartial : eval::WindowRule::kFull;
  std::map<std::string, double> ade_sum, fde_sum;
  for (const PathScene& scene : scenes) {
    inference::InferenceParams used = product;
    if (chosen == "leave-one-scene-out") {
      std::vector<eval::FitScene> training;
      for (const GoalScene& g : goal_scenes)
        if (g.name != scene.name) training.push_back({g.name, &g.samples, &g.goals, &g.scored});
      used = eval::fitInferenceParams(training, {}, eval::fitStart()).params;
    }
    scorePathScene(scene, used, rule, out["scenes"][scene.name], ade_sum, fde_sum);
  }
  for (const char* m : kMethods)
    out["methods"][m] = {{"ade", ade_sum[m] / static_cast<double>(scenes.size())},
                         {"fde", fde_sum[m] / static_cast<double>(scenes.size())}};
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (o.as_json) std::cout << out.dump() << "\n";
  else printPathsText(chosen, o.windows, scenes, out);
  return 0;
}

}  // namespace intent::eval_cli
