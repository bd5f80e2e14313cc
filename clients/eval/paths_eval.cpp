#include "paths_eval.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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
    "  The comparison (constant_velocity, served, most_likely_goal, posterior_weighted) is on the\n"
    "  people of each recording's second half: its goals are discovered from the endpoints of the\n"
    "  first half. served: what GET /v1/agents serves (intentd's inference stage, replayed).\n"
    "  leave-one-scene-out (the default): the product's parameters for a scene are fitted\n"
    "  (intent-eval fit's objective) on the four other scenes, and the served path's turn time is\n"
    "  the one with the lowest mean ADE there; as-is: --params or the defaults (turn time 4 s).";

constexpr const char* kMethods[] = {"constant_velocity_all", "constant_velocity", "served", "most_likely_goal",
                                    "posterior_weighted"};

// The served model's turn times a fold chooses from (s): the one with the lowest mean ADE over
// the training scenes' windows.
constexpr double kTurnTimes[] = {1.0, 2.0, 3.0, 4.0, 6.0, 8.0};

json errorsJson(const eval::PathErrors& e) { return {{"ade", e.ade()}, {"fde", e.fde()}, {"windows", e.windows}}; }

// A scene's people of each recording's second half (their goals discovered from the first
// half's endpoints), every method; goals: how many were discovered.
eval::PathResult comparisonOf(const PathScene& scene, const inference::InferenceParams& used,
                              const eval::PathEvalParams& windows, std::size_t& goals) {
  eval::PathResult comparison;
  comparison.candidates.resize(windows.candidates.size());
  for (const auto& recording : scene.recordings) {
    const auto split = eval::splitForDiscovery(recording);
    const auto found = inference::discoverGoals(split.endpoints);
    goals += found.size();
    eval::PathEvalParams half = windows;
    half.scored_ids = split.evaluate;
    const eval::PathResult r = eval::evaluatePaths(recording, found, used, half);
    comparison.constant_velocity.merge(r.constant_velocity);
    comparison.served.merge(r.served);
    comparison.most_likely_goal.merge(r.most_likely_goal);
    comparison.posterior_weighted.merge(r.posterior_weighted);
    for (std::size_t c = 0; c < r.candidates.size(); ++c) comparison.candidates[c].merge(r.candidates[c]);
  }
  return comparison;
}

// The served turn time for a fold: the lowest mean ADE over the other scenes (not `held_out`),
// with the fold's inference parameters; into `fit` the training ADE of every candidate.
double chooseTurnTime(const std::vector<PathScene>& scenes, const std::string& held_out,
                      const inference::InferenceParams& used, eval::WindowRule rule, json& fit) {
  eval::PathEvalParams windows;
  windows.windows = rule;
  for (double tau : kTurnTimes) {
    inference::PredictionParams c;
    c.turn_time_s = tau;
    windows.candidates.push_back(c);
  }
  std::vector<double> ade(windows.candidates.size(), 0.0);
  std::size_t training = 0, goals = 0;
  for (const PathScene& scene : scenes) {
    if (scene.name == held_out) continue;
    ++training;
    const eval::PathResult r = comparisonOf(scene, used, windows, goals);
    for (std::size_t c = 0; c < ade.size(); ++c) ade[c] += r.candidates[c].ade();
  }
  std::size_t best = 0;
  for (std::size_t c = 0; c < ade.size(); ++c) {
    fit["candidates"].push_back(
        {{"turn_time_s", kTurnTimes[c]}, {"training_ade", ade[c] / static_cast<double>(training)}});
    if (ade[c] < ade[best]) best = c;
  }
  fit["turn_time_s"] = kTurnTimes[best];
  return kTurnTimes[best];
}

// One scene's methods' errors into block (and the sums over scenes), with parameters `used`
// and the served path model `served`.
void scorePathScene(const PathScene& scene, const inference::InferenceParams& used,
                    const inference::PredictionParams& served, eval::WindowRule rule, json& block,
                    std::map<std::string, double>& ade_sum, std::map<std::string, double>& fde_sum) {
  eval::PathResult all;
  std::size_t goals = 0;
  eval::PathEvalParams windows;
  windows.windows = rule;
  windows.served = served;
  for (const auto& recording : scene.recordings)
    all.constant_velocity.merge(eval::evaluatePaths(recording, {}, used, windows).constant_velocity);
  const eval::PathResult comparison = comparisonOf(scene, used, windows, goals);
  const eval::PathErrors* by_name[] = {&all.constant_velocity, &comparison.constant_velocity, &comparison.served,
                                       &comparison.most_likely_goal, &comparison.posterior_weighted};
  for (std::size_t m = 0; m < std::size(kMethods); ++m) {
    block[kMethods[m]] = errorsJson(*by_name[m]);
    ade_sum[kMethods[m]] += by_name[m]->ade();
    fde_sum[kMethods[m]] += by_name[m]->fde();
  }
  block["goals"] = goals;
  block["params"] = data::inferenceParamsJson(used);
  block["turn_time_s"] = served.turn_time_s;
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
    inference::PredictionParams served;  // intentd's path model
    json& block = out["scenes"][scene.name];
    if (chosen == "leave-one-scene-out") {
      std::vector<eval::FitScene> training;
      for (const GoalScene& g : goal_scenes)
        if (g.name != scene.name) training.push_back({g.name, &g.samples, &g.goals, &g.scored});
      used = eval::fitInferenceParams(training, {}, eval::fitStart()).params;
      // The site learns as it runs, as `intent-eval fit` ships it: the route weight of the four others.
      used.learn_from_tracks = true;
      used.route_weight = eval::fitRouteEvidence(training, {}, used).route_weight;
      block["route_weight"] = used.route_weight;
      served.turn_time_s = chooseTurnTime(scenes, scene.name, used, rule, block["path_fit"]);
    }
    try {
      scorePathScene(scene, used, served, rule, block, ade_sum, fde_sum);
    } catch (const std::invalid_argument& e) {
      // GoalInference refusing the parameters for these goals (a prior or route map over others).
      std::fprintf(stderr, "intent-eval: %s: %s\n", params_given ? o.params_file.c_str() : "parameters", e.what());
      return 1;
    }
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
