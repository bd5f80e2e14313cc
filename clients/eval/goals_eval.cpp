#include "goals_eval.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/finite_number.h"
#include "eval/goal_fit.h"
#include "goal_scenes.h"
#include "goals_report.h"
#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"
#include "intent/data/trajectories.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

constexpr const char* kGoalsUsage =
    "usage: intent-eval goals --data DIR [--protocol leave-one-scene-out|as-is] [--params P.json] [--json]\n"
    "                         [--max-goal-distance M] [--posteriors OUT.csv]\n"
    "       intent-eval goals --trajectories F.csv (--goals G.csv | --discover-goals) [--dedupe]\n"
    "                         [--params P.json] [--json] [--posteriors OUT.csv]\n"
    "       intent-eval fit --data DIR --out P.json\n"
    "  --data DIR           the ETH/UCY folder (../shared/data/eth_ucy): eth, hotel, univ, zara01, zara02\n"
    "  --protocol           leave-one-scene-out (default with --data): the product's parameters of each\n"
    "                       scene fitted on the four others; as-is: --params (or the defaults) everywhere\n"
    "  --params P.json      fitted parameters (intent-eval fit --out); implies --protocol as-is\n"
    "  --trajectories F     CSV t,id,x,y (seconds, metres)\n"
    "  --dedupe             keep the first of rows repeating an id at one time, and count the others\n"
    "  --goals F            CSV id,x,y,radius (metres), or JSON {\"goals\": [{\"id\", \"x\", \"y\", \"radius\"}]}\n"
    "  --discover-goals     goals from track endpoints of the first half; score the second half\n"
    "  --max-goal-distance  skip trajectories ending farther than this from every goal (default 6 m)\n"
    "  --json               one JSON object instead of tables\n"
    "  --posteriors OUT     also write every scored trajectory's posterior at each fraction, per method,\n"
    "                       as CSV scene,method,id,fraction,true_goal,interacting,posterior (p per goal,\n"
    "                       ';'-separated, in goal order)\n";

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "intent-eval: %s\n%s", problem.c_str(), kGoalsUsage);
  std::exit(2);
}

std::vector<eval::FitScene> fitScenes(const std::vector<GoalScene>& scenes, std::size_t leave_out) {
  std::vector<eval::FitScene> out;
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (i != leave_out) out.push_back({scenes[i].name, &scenes[i].samples, &scenes[i].goals, &scenes[i].scored});
  return out;
}

json fitJson(const eval::FitResult& fit) {
  return {{"params", data::inferenceParamsJson(fit.params)},
          {"fit", {{"trained_on", fit.trained_on}, {"nll", fit.nll}, {"evaluations", fit.evaluations},
                   {"objective", "mean NLL of the true goal, all scored trajectories and fractions"}}}};
}

}  // namespace

int runGoals(int argc, char** argv) {
  std::optional<std::string> data_dir, trajectories, goals_file, params_file, protocol, posteriors_file;
  bool discover = false, as_json = false, dedupe = false;
  eval::GoalEvalParams params;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--data") data_dir = value();
    else if (arg == "--trajectories") trajectories = value();
    else if (arg == "--goals") goals_file = value();
    else if (arg == "--params") params_file = value();
    else if (arg == "--protocol") protocol = value();
    else if (arg == "--posteriors") posteriors_file = value();
    else if (arg == "--discover-goals") discover = true;
    else if (arg == "--dedupe") dedupe = true;
    else if (arg == "--json") as_json = true;
    else if (arg == "--max-goal-distance") {
      const auto v = toFiniteNumber(value());
      if (!v || !(*v > 0.0)) usage("--max-goal-distance needs a positive number of metres");
      params.max_goal_distance_m = *v;
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kGoalsUsage, stdout);
      return 0;
    } else usage("unknown argument '" + arg + "'");
  }
  if (data_dir.has_value() == trajectories.has_value()) usage("give exactly one of --data or --trajectories");
  if (trajectories && goals_file.has_value() == discover) usage("with --trajectories give exactly one of --goals or --discover-goals");
  if (data_dir && (goals_file || discover)) usage("--goals and --discover-goals go with --trajectories");
  if (data_dir && dedupe) usage("--dedupe goes with --trajectories");
  if (protocol && *protocol != "leave-one-scene-out" && *protocol != "as-is")
    usage("unknown protocol '" + *protocol + "' (leave-one-scene-out or as-is)");
  const std::string chosen = protocol ? *protocol : (data_dir && !params_file ? "leave-one-scene-out" : "as-is");
  if (chosen == "leave-one-scene-out" && (trajectories || params_file))
    usage("leave-one-scene-out fits its own parameters on the ETH/UCY scenes: not with --trajectories or --params");

  std::vector<GoalScene> scenes;
  inference::InferenceParams product;
  json out;
  try {
    if (params_file) {
      const auto file = data::readInferenceParams(*params_file);
      product = file.params;
      out["params_file"] = *params_file;
    }
    if (data_dir) {
      if (!std::filesystem::is_directory(*data_dir)) usage("no such folder: " + *data_dir);
      scenes = ethUcyGoalScenes(*data_dir);
    } else {
      auto set = data::readTrajectoriesCsv(*trajectories, dedupe);
      if (dedupe) out["duplicates_dropped"] = set.duplicates_dropped;
      if (dedupe && !as_json) std::printf("--dedupe: %zu repeated (id, t) rows left out\n", set.duplicates_dropped);
      const std::string name = std::filesystem::path(*trajectories).stem().string();
      scenes.push_back(discover ? withDiscoveredGoals(name, std::move(set.samples), "discovered")
                                : withListedGoals(name, std::move(set.samples), data::readGoals(*goals_file),
                                                  "from " + *goals_file));
    }
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }

  std::ofstream posteriors;
  if (posteriors_file) {
    posteriors.open(*posteriors_file);
    if (!posteriors) {
      std::fprintf(stderr, "intent-eval: cannot write %s\n", posteriors_file->c_str());
      return 1;
    }
    params.keep_posteriors = true;
    writePosteriorsHeader(posteriors);
  }
  const auto started = std::chrono::steady_clock::now();
  std::vector<eval::SceneResult> results;
  out["protocol"] = chosen;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const GoalScene& scene = scenes[s];
    if (scene.goals.empty()) {
      std::fprintf(stderr, "intent-eval: %s: no goals\n", scene.name.c_str());
      return 1;
    }
    json& block = out["scenes"][scene.name];
    inference::InferenceParams used = product;
    if (chosen == "leave-one-scene-out") {
      const auto training = fitScenes(scenes, s);
      const eval::FitResult fit = eval::fitInferenceParams(training, params, eval::fitStart());
      used = fit.params;
      block["fit"] = fitJson(fit);
    }
    results.push_back(eval::evaluateGoals(scene.samples, scene.goals, scene.scored, eval::standardMethods(used), params));
    if (posteriors_file) writePosteriors(posteriors, scene.name, results.back(), params.observed_fractions);
    const json scored = goalResultJson(results.back(), params.observed_fractions);
    for (const auto& [k, v] : scored.items()) block[k] = v;
    block["goals"] = scene.goal_source;
    block["params"] = data::inferenceParamsJson(used);
  }
  const eval::SceneResult total = eval::pool(results);
  const json pooled = goalResultJson(total, params.observed_fractions);
  for (const auto& [k, v] : pooled.items()) out[k] = v;
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (posteriors_file) {
    posteriors.flush();
    if (!posteriors) {
      std::fprintf(stderr, "intent-eval: cannot write %s\n", posteriors_file->c_str());
      return 1;
    }
  }

  if (as_json) {
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("protocol: %s\n", chosen.c_str());
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    printGoalTable(scenes[s].name, results[s], params.observed_fractions, false);
    std::printf("  goals: %s\n  params: %s\n\n", scenes[s].goal_source.c_str(),
                out["scenes"][scenes[s].name]["params"].dump().c_str());
  }
  printGoalTable("all scenes", total, params.observed_fractions, true);
  std::printf("(%.1f s)\n", out["seconds"].get<double>());
  return 0;
}

int runFit(int argc, char** argv) {
  std::optional<std::string> data_dir, out_path;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--data") data_dir = value();
    else if (arg == "--out") out_path = value();
    else if (arg == "--help" || arg == "-h") {
      std::fputs(kGoalsUsage, stdout);
      return 0;
    } else usage("unknown argument '" + arg + "'");
  }
  if (!data_dir || !out_path) usage("fit needs --data DIR and --out P.json");
  if (!std::filesystem::is_directory(*data_dir)) usage("no such folder: " + *data_dir);
  std::vector<GoalScene> scenes;
  try {
    scenes = ethUcyGoalScenes(*data_dir);
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  const auto training = fitScenes(scenes, scenes.size());
  const eval::FitResult fit = eval::fitInferenceParams(training, {}, eval::fitStart());
  std::ofstream file(*out_path);
  file << fitJson(fit).dump(2) << "\n";
  if (!file) {
    std::fprintf(stderr, "intent-eval: cannot write %s\n", out_path->c_str());
    return 1;
  }
  std::printf("fitted on %zu scenes (%zu evaluations): NLL %.4f -> %s\n%s\n", training.size(), fit.evaluations,
              fit.nll, out_path->c_str(), data::inferenceParamsJson(fit.params).dump().c_str());
  return 0;
}

}  // namespace intent::eval_cli
