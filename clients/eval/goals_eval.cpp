#include "goals_eval.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/goal_fit.h"
#include "goal_scenes.h"
#include "goals_report.h"
#include "inference/goal_prior.h"
#include "intent/cli/cli.h"
#include "intent/data/data_file_error.h"
#include "intent/data/inference_params_json.h"
#include "intent/data/trajectories.h"
#include "route_fit.h"
#include "shipped_params.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

// What a scene's unscored history teaches (none for scenes with listed goals, whose every track is
// scored): its route map and goal transition prior (inference/route_map.h, goal_prior.h).
struct SceneHistory {
  std::shared_ptr<const inference::RouteMap> routes;
  std::vector<std::vector<double>> transitions;
};

std::vector<SceneHistory> sceneHistories(const std::vector<GoalScene>& scenes, const eval::GoalEvalParams& params) {
  std::vector<SceneHistory> out;
  for (const GoalScene& scene : scenes) {
    SceneHistory& h = out.emplace_back();
    if (scene.history_ends.empty()) continue;
    inference::RouteMapParams route_params;
    route_params.max_goal_distance_m = params.max_goal_distance_m;
    h.routes = std::make_shared<const inference::RouteMap>(scene.goals, historyTracks(scene), route_params);
    h.transitions =
        inference::goalTransitions(scene.goals, scene.history_starts, scene.history_ends, params.max_goal_distance_m);
  }
  return out;
}

std::vector<eval::FitScene> fitScenes(const std::vector<GoalScene>& scenes, const std::vector<SceneHistory>& history,
                                      std::size_t leave_out) {
  std::vector<eval::FitScene> out;
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (i != leave_out)
      out.push_back({scenes[i].name, &scenes[i].samples, &scenes[i].goals, &scenes[i].scored, history[i].routes,
                     history[i].transitions});
  return out;
}

json routeFitJson(const eval::RouteFit& fit, bool learning) {
  json tried = json::array();
  for (const auto& [v, nll] : fit.tried) tried.push_back({{"route_weight", v}, {"nll", nll}});
  return {{"route_weight", fit.route_weight},
          {"trained_on", fit.trained_on},
          {"nll", fit.nll},
          {"tried", tried},
          {"objective", learning
                            ? "mean NLL of the true goal, each training scene learning as it is replayed"
                            : "mean NLL of the true goal, with each training scene's own routes and transition prior"}};
}

json fitJson(const eval::FitResult& fit) {
  return {{"params", data::inferenceParamsJson(fit.params)},
          {"fit",
           {{"trained_on", fit.trained_on},
            {"nll", fit.nll},
            {"evaluations", fit.evaluations},
            {"objective", "mean NLL of the true goal, all scored trajectories and fractions"}}}};
}

// Reads --params and the scenes into product, scenes and out; the exit code when that fails.
std::optional<int> readGoalsInput(const GoalsOptions& o, inference::InferenceParams& product,
                                  std::vector<GoalScene>& scenes, json& out) {
  try {
    if (o.given("--params")) {
      const auto file = data::readInferenceParams(o.params_file);
      product = file.params;
      out["params_file"] = o.params_file;
    } else if (o.given("--trajectories")) {
      // A held-out set is scored with the model fitted elsewhere: the shipped fit, if here.
      if (const auto shipped = shippedParamsFile()) {
        product = data::readInferenceParams(shipped->string()).params;
        out["params_file"] = shipped->string();
        if (!o.as_json) std::printf("params: %s (the shipped fit; --params to choose)\n", shipped->c_str());
      }
    }
    if (o.given("--data")) {
      scenes = ethUcyGoalScenes(o.data_dir);
    } else {
      auto set = data::readTrajectoriesCsv(o.trajectories, o.dedupe);
      if (o.dedupe) out["duplicates_dropped"] = set.duplicates_dropped;
      if (o.dedupe && !o.as_json) std::printf("--dedupe: %zu repeated (id, t) rows left out\n", set.duplicates_dropped);
      const std::string name = std::filesystem::path(o.trajectories).stem().string();
      scenes.push_back(o.discover ? withDiscoveredGoals(name, std::move(set.samples), "discovered")
                                  : withListedGoals(name, std::move(set.samples), data::readGoals(o.goals_file),
                                                    "from " + o.goals_file));
    }
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  return std::nullopt;
}

// The standard methods and, beside them, the product's and constant velocity's with a goal prior
// from the scene's unscored history (inference/goal_prior.h; uniform where it has none): evidence
// the standard constant_velocity does not use, reported apart.
// With a route map too (`_routes`, and `_routes_transition_prior` with both), counted at
// route_weight (the fold's fit); and learning as the site runs (`_learning`), at learning_weight.
std::vector<eval::Method> withHistoryPrior(std::vector<eval::Method> methods, const GoalScene& scene,
                                           const SceneHistory& history, double route_weight, double learning_weight,
                                           const eval::GoalEvalParams& params) {
  const auto prior = inference::goalPriorFromEnds(scene.goals, scene.history_ends, params.max_goal_distance_m);
  const std::size_t standard = methods.size();
  for (std::size_t m = 0; m < standard; ++m) {
    if (methods[m].name != "counterfactual" && methods[m].name != "constant_velocity") continue;
    eval::Method learning = methods[m];
    learning.name += "_learning";
    learning.params.learn_from_tracks = true;
    learning.params.route_weight = learning_weight;
    methods.push_back(std::move(learning));
    eval::Method with = methods[m];
    with.name += "_history_prior";
    with.params.initial_prior = prior;
    methods.push_back(with);
    with.name = methods[m].name + "_transition_prior";
    with.params.initial_prior.clear();
    with.params.prior_from_goal = history.transitions;
    methods.push_back(with);
    with.name = methods[m].name + "_routes_transition_prior";
    with.params.routes = history.routes;
    with.params.route_weight = route_weight;
    methods.push_back(with);
    with.name = methods[m].name + "_routes";
    with.params.prior_from_goal.clear();
    methods.push_back(std::move(with));
  }
  return methods;
}

// Scores every scene into results and out["scenes"] (under leave-one-scene-out with the
// parameters fitted on the other scenes), each scene's posteriors to `posteriors` when open.
std::optional<int> scoreGoalScenes(const std::vector<GoalScene>& scenes, const std::string& chosen,
                                   const inference::InferenceParams& product, const eval::GoalEvalParams& params,
                                   std::ofstream* posteriors, std::vector<eval::SceneResult>& results, json& out) {
  for (const GoalScene& scene : scenes)
    if (scene.goals.empty()) {
      std::fprintf(stderr, "intent-eval: %s: no goals\n", scene.name.c_str());
      return 1;
    }
  const std::vector<SceneHistory> history = sceneHistories(scenes, params);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const GoalScene& scene = scenes[s];
    json& block = out["scenes"][scene.name];
    inference::InferenceParams used = product;
    double route_weight = product.route_weight;
    double learning_weight = product.learn_from_tracks ? product.route_weight : kDefaultRouteWeight;
    if (chosen == "leave-one-scene-out") {
      const auto training = fitScenes(scenes, history, s);
      const eval::FitResult fit = eval::fitInferenceParams(training, params, eval::fitStart());
      used = fit.params;
      block["fit"] = fitJson(fit);
      const eval::RouteFit route_fit = eval::fitRouteEvidence(training, params, used);
      route_weight = route_fit.route_weight;
      block["route_fit"] = routeFitJson(route_fit, false);
      inference::InferenceParams learning = used;
      learning.learn_from_tracks = true;
      const eval::RouteFit learning_fit = eval::fitRouteEvidence(training, params, learning);
      learning_weight = learning_fit.route_weight;
      block["learning_fit"] = routeFitJson(learning_fit, true);
    }
    used.route_weight = 0.0;  // the standard methods use no history
    used.learn_from_tracks = false;
    const auto methods =
        withHistoryPrior(eval::standardMethods(used), scene, history[s], route_weight, learning_weight, params);
    results.push_back(eval::evaluateGoals(scene.samples, scene.goals, scene.scored, methods, params));
    if (posteriors) writePosteriors(*posteriors, scene.name, results.back(), params.observed_fractions);
    const json scored = goalResultJson(results.back(), params.observed_fractions);
    for (const auto& [k, v] : scored.items()) block[k] = v;
    block["goals"] = scene.goal_source;
    block["params"] = data::inferenceParamsJson(used);
  }
  return std::nullopt;
}

void printGoalsText(const std::string& chosen, const std::vector<GoalScene>& scenes,
                    const std::vector<eval::SceneResult>& results, const eval::SceneResult& total,
                    const eval::GoalEvalParams& params, const json& out) {
  std::printf("protocol: %s\n", chosen.c_str());
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    printGoalTable(scenes[s].name, results[s], params.observed_fractions, false);
    std::printf("  goals: %s\n  params: %s\n\n", scenes[s].goal_source.c_str(),
                out["scenes"][scenes[s].name]["params"].dump().c_str());
  }
  printGoalTable("all scenes", total, params.observed_fractions, true);
  std::printf("(%.1f s)\n", out["seconds"].get<double>());
}

int cannotWrite(const std::string& path) {
  std::fprintf(stderr, "intent-eval: cannot write %s\n", path.c_str());
  return 1;
}

}  // namespace

CLI::App* addGoalsCommand(CLI::App& app, GoalsOptions& o) {
  CLI::App* cmd = app.add_subcommand("goals", "how early and how surely the goal of each person is inferred");
  o.command = cmd;
  cmd->footer(
      "  intent-eval goals --data DIR [--protocol leave-one-scene-out|as-is] [--params P.json] [--json]\n"
      "                    [--max-goal-distance M] [--posteriors OUT.csv]\n"
      "  intent-eval goals --trajectories F.csv (--goals G.csv | --discover-goals) [--dedupe]\n"
      "                    [--params P.json] [--json] [--posteriors OUT.csv]");
  auto* data = cmd->add_option("--data", o.data_dir,
                               "the ETH/UCY folder (../shared/data/eth_ucy): eth, hotel, univ, zara01, zara02")
                   ->check(CLI::ExistingDirectory);
  auto* trajectories = cmd->add_option("--trajectories", o.trajectories, "CSV t,id,x,y (seconds, metres)")
                           ->check(cli::nonEmpty())
                           ->excludes(data);
  auto* goals = cmd->add_option("--goals", o.goals_file,
                                "CSV id,x,y,radius (metres), or JSON {\"goals\": [{\"id\", \"x\", \"y\", \"radius\"}]}")
                    ->check(cli::nonEmpty())
                    ->needs(trajectories);
  cmd->add_flag("--discover-goals", o.discover, "goals from track endpoints of the first half; score the second half")
      ->needs(trajectories)
      ->excludes(goals);
  cmd->add_flag("--dedupe", o.dedupe, "keep the first of rows repeating an id at one time, and count the others")
      ->needs(trajectories);
  cmd->add_option("--protocol", o.protocol,
                  "leave-one-scene-out (default with --data): the product's parameters of each scene fitted on the "
                  "four others; as-is: --params (or the defaults) everywhere")
      ->check(CLI::IsMember({"leave-one-scene-out", "as-is"}));
  cmd->add_option("--params", o.params_file, "fitted parameters (intent-eval fit --out); implies --protocol as-is")
      ->check(cli::nonEmpty());
  cmd->add_option("--max-goal-distance", o.eval.max_goal_distance_m,
                  "skip trajectories ending farther than this from every goal (m)")
      ->check(cli::positive())
      ->capture_default_str();
  cmd->add_option("--posteriors", o.posteriors_file,
                  "also write every scored trajectory's posterior at each fraction, per method, as CSV "
                  "scene,method,id,fraction,true_goal,interacting,posterior (p per goal, ';'-separated, in goal order)")
      ->check(cli::nonEmpty());
  cmd->add_flag("--json", o.as_json, "one JSON object instead of tables");
  return cmd;
}

int runGoals(const GoalsOptions& o) {
  const bool from_data = o.given("--data"), from_csv = o.given("--trajectories");
  const bool params_given = o.given("--params");
  if (!from_data && !from_csv) return cli::refuse("intent-eval", "give exactly one of --data or --trajectories");
  if (from_csv && !o.given("--goals") && !o.discover)
    return cli::refuse("intent-eval", "with --trajectories give exactly one of --goals or --discover-goals");
  const std::string chosen =
      o.given("--protocol") ? o.protocol : (from_data && !params_given ? "leave-one-scene-out" : "as-is");
  if (chosen == "leave-one-scene-out" && (from_csv || params_given))
    return cli::refuse(
        "intent-eval",
        "leave-one-scene-out fits its own parameters on the ETH/UCY scenes: not with --trajectories or --params");
  std::vector<GoalScene> scenes;
  inference::InferenceParams product;
  json out;
  if (const auto failed = readGoalsInput(o, product, scenes, out)) return *failed;
  eval::GoalEvalParams params = o.eval;
  std::ofstream posteriors;
  if (o.given("--posteriors")) {
    posteriors.open(o.posteriors_file);
    if (!posteriors) return cannotWrite(o.posteriors_file);
    params.keep_posteriors = true;
    writePosteriorsHeader(posteriors);
  }
  const auto started = std::chrono::steady_clock::now();
  std::vector<eval::SceneResult> results;
  out["protocol"] = chosen;
  std::ofstream* posteriors_out = o.given("--posteriors") ? &posteriors : nullptr;
  try {
    if (const auto failed = scoreGoalScenes(scenes, chosen, product, params, posteriors_out, results, out))
      return *failed;
  } catch (const std::invalid_argument& e) {
    // GoalInference refusing the parameters for these goals (a prior or route map over others).
    std::fprintf(stderr, "intent-eval: %s: %s\n", params_given ? o.params_file.c_str() : "parameters", e.what());
    return 1;
  }
  const eval::SceneResult total = eval::pool(results);
  const json pooled = goalResultJson(total, params.observed_fractions);
  for (const auto& [k, v] : pooled.items()) out[k] = v;
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (posteriors_out) {
    posteriors.flush();
    if (!posteriors) return cannotWrite(o.posteriors_file);
  }
  if (o.as_json) std::cout << out.dump() << "\n";
  else printGoalsText(chosen, scenes, results, total, params, out);
  return 0;
}

CLI::App* addFitCommand(CLI::App& app, FitOptions& o) {
  CLI::App* cmd = app.add_subcommand("fit", "fit the product's inference parameters on every ETH/UCY scene");
  cmd->add_option("--data", o.data_dir, "the ETH/UCY folder (../shared/data/eth_ucy)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o.out_path, "where to write the parameters (P.json, for --params)")
      ->required()
      ->check(cli::nonEmpty());
  return cmd;
}

int runFit(const FitOptions& o) {
  std::vector<GoalScene> scenes;
  try {
    scenes = ethUcyGoalScenes(o.data_dir);
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  }
  const auto training = fitScenes(scenes, sceneHistories(scenes, {}), scenes.size());
  eval::FitResult fit = eval::fitInferenceParams(training, {}, eval::fitStart());
  // The site learns as it runs (as intent-eval goals' *_learning methods): how much its routes count.
  fit.params.learn_from_tracks = true;
  const eval::RouteFit route_fit = eval::fitRouteEvidence(training, {}, fit.params);
  fit.params.route_weight = route_fit.route_weight;
  json doc = fitJson(fit);
  doc["fit"]["route_fit"] = routeFitJson(route_fit, true);
  std::ofstream file(o.out_path);
  file << doc.dump(2) << "\n";
  if (!file) return cannotWrite(o.out_path);
  std::printf("fitted on %zu scenes (%zu evaluations): NLL %.4f -> %s\n%s\n", training.size(), fit.evaluations, fit.nll,
              o.out_path.c_str(), data::inferenceParamsJson(fit.params).dump().c_str());
  return 0;
}

}  // namespace intent::eval_cli
