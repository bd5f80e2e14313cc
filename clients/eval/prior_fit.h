#pragma once
// intent-eval fit-prior: a site's goal transition prior learnt from its own history (where the
// tracks that started at each goal ended) and its route map (where the people walking each way
// went, route_fit.h), written into the inference parameter file intentd reads (site
// "inference_params", --inference-params).

#include <string>

#include <CLI/CLI.hpp>

namespace intent::eval_cli {

struct FitPriorOptions {
  std::string trajectories, goals_file, params_file, out_path;
  double max_distance_m = 6.0;  // a track's start or end counts for its nearest goal within this
  bool dedupe = false;
  bool no_routes = false;  // leave the route map out
};

CLI::App* addFitPriorCommand(CLI::App& app, FitPriorOptions& options);
// 0 written, 1 a bad or unwritable file.
int runFitPrior(const FitPriorOptions& options);

}  // namespace intent::eval_cli
