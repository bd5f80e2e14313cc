#include "prior_fit.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "inference/goal_prior.h"
#include "intent/cli/cli.h"
#include "intent/data/data_file_error.h"
#include "intent/data/goal_prior_json.h"
#include "intent/data/inference_params_json.h"
#include "intent/data/trajectories.h"
#include "route_fit.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

// Each track's first and last position (by time), in id order.
void trackEnds(const std::vector<eval::TrajectorySample>& samples, std::vector<Vec2>& starts, std::vector<Vec2>& ends) {
  std::map<std::uint64_t, std::pair<const eval::TrajectorySample*, const eval::TrajectorySample*>> by_id;
  for (const auto& s : samples) {
    auto [it, fresh] = by_id.try_emplace(s.id, &s, &s);
    if (fresh) continue;
    if (s.t_s < it->second.first->t_s) it->second.first = &s;
    if (s.t_s > it->second.second->t_s) it->second.second = &s;
  }
  for (const auto& [id, first_last] : by_id) {
    starts.push_back(first_last.first->position);
    ends.push_back(first_last.second->position);
  }
}

// The file to write: --params' document (its fitted values and provenance) or empty "params"
// (intentd's defaults), with the prior learnt from these tracks beside them. Throws
// DataFileError for a bad --params file.
json priorFile(const FitPriorOptions& o, const std::vector<inference::Goal>& goals,
               const std::vector<eval::TrajectorySample>& samples) {
  json doc = {{"params", json::object()}};
  if (!o.params_file.empty()) {
    doc = data::readInferenceParams(o.params_file).document;
    doc.erase("file");
  }
  std::vector<Vec2> starts, ends;
  trackEnds(samples, starts, ends);
  inference::InferenceParams params;
  params.prior_from_goal = inference::goalTransitions(goals, starts, ends, o.max_distance_m);
  params.prior_from_goal_distance_m = o.max_distance_m;
  // goalTransitions starts every cell at 1 (Laplace): what is above that was counted.
  double counted = 0.0;
  for (const auto& row : params.prior_from_goal)
    for (const double w : row) counted += w - 1.0;
  json prior = data::goalPriorJson(goals, params);
  prior["learnt_from"] = {{"trajectories", o.trajectories},
                          {"goals", o.goals_file},
                          {"tracks", starts.size()},
                          {"tracks_counted", std::lround(counted)},
                          {"rule",
                           "row h: 1 + the tracks that started nearest goal h and ended nearest each goal, "
                           "both within distance_m, normalised"}};
  doc["prior_from_goal"] = prior;
  if (!o.no_routes) {
    doc["routes"] = learntRoutes(goals, samples, o.trajectories, o.goals_file);
    // How much it counts: --params' value when it has one, else the default.
    json& given = doc["params"]["route_weight"];
    if (!given.is_number() || given.get<double>() == 0.0) given = kDefaultRouteWeight;
  }
  return doc;
}

}  // namespace

CLI::App* addFitPriorCommand(CLI::App& app, FitPriorOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "fit-prior", "learn a site's goal transition prior from its own tracks, into an intentd parameter file");
  cmd->add_option("--trajectories", o.trajectories, "the site's past tracks (CSV: id,t,x,y in metres and seconds)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--goals", o.goals_file, "the site's goals (the JSON of GET /v1/goals or the site's, or CSV)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--params", o.params_file, "a fitted parameter file (intent-eval fit) to add the prior to")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-distance", o.max_distance_m,
                  "a track's start or end counts for its nearest goal within this many metres (default 6)")
      ->check(cli::positive());
  cmd->add_flag("--no-routes", o.no_routes,
                "leave out the route map (where the people walking each way went) and its route_weight");
  cmd->add_flag("--dedupe", o.dedupe, "keep the first of rows repeating an (id, t) and count the rest");
  cmd->add_option("--out", o.out_path, "where to write the parameter file (for intentd --inference-params)")
      ->required()
      ->check(cli::nonEmpty());
  return cmd;
}

int runFitPrior(const FitPriorOptions& o) {
  json doc;
  try {
    const std::vector<inference::Goal> goals = data::readGoals(o.goals_file);
    const data::TrajectorySet set = data::readTrajectoriesCsv(o.trajectories, o.dedupe);
    if (o.dedupe) std::printf("--dedupe: %zu repeated (id, t) rows left out\n", set.duplicates_dropped);
    doc = priorFile(o, goals, set.samples);
    // What intentd will read back: refused here, not at the site's start.
    data::inferenceParamsFromJson(doc, o.out_path);
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    // RouteMap's refusals of the tracks themselves (a span of more cells than it takes).
    std::fprintf(stderr, "intent-eval: %s: %s\n", o.trajectories.c_str(), e.what());
    return 1;
  }
  std::ofstream file(o.out_path);
  file << doc.dump(2) << "\n";
  if (!file) {
    std::fprintf(stderr, "intent-eval: cannot write %s\n", o.out_path.c_str());
    return 1;
  }
  const json& from = doc["prior_from_goal"]["learnt_from"];
  std::printf(
      "goal transition prior over %zu goals from %zu tracks (%zu start and end within %.1f m of a goal) -> %s\n",
      doc["prior_from_goal"]["goals"].size(), from["tracks"].get<std::size_t>(),
      from["tracks_counted"].get<std::size_t>(), o.max_distance_m, o.out_path.c_str());
  if (doc.contains("routes")) {
    const json& routes = doc["routes"];
    std::printf(
        "route map of %zu x %zu cells of %.1f m from %zu tracks (%zu end within %.1f m of a goal), "
        "route_weight %g\n",
        routes["size"][0].get<std::size_t>(), routes["size"][1].get<std::size_t>(), routes["cell_m"].get<double>(),
        routes["learnt_from"]["tracks"].get<std::size_t>(), routes["learnt_from"]["tracks_counted"].get<std::size_t>(),
        routes["max_goal_distance_m"].get<double>(), doc["params"]["route_weight"].get<double>());
  }
  return 0;
}

}  // namespace intent::eval_cli
