// intent-eval: offline evaluations on recorded data, one subcommand each (intent-eval --help,
// intent-eval COMMAND --help):
//   intent-eval tracking ...  CLEAR MOT: MOT files, PETS09-S2L1, WILDTRACK, a recording (tracking_eval.cpp)
//   intent-eval goals ...     goal inference on ETH/UCY or any CSV trajectories (goals_eval.cpp)
//   intent-eval fit ...       the inference parameters fitted on ETH/UCY (goals_eval.cpp)
//   intent-eval fit-prior ... a site's goal transition prior from its own tracks (prior_fit.cpp)
//   intent-eval paths ...     ADE / FDE forecasting on ETH/UCY (paths_eval.cpp)
// Each command declares its own options beside its code; main only assembles them.
// Exit status: 0 done, 1 a bad or unwritable file, 2 a bad command line.

#include "goals_eval.h"
#include "intent/cli/cli.h"
#include "paths_eval.h"
#include "prior_fit.h"
#include "tracking_eval.h"

int main(int argc, char** argv) {
  namespace ec = intent::eval_cli;
  CLI::App app{"intent-eval: offline evaluations on recorded data.", "intent-eval"};
  app.require_subcommand(1);
  ec::TrackingOptions tracking;
  ec::GoalsOptions goals;
  ec::FitOptions fit;
  ec::FitPriorOptions fit_prior;
  ec::PathsOptions paths;
  const CLI::App* tracking_cmd = ec::addTrackingCommand(app, tracking);
  const CLI::App* goals_cmd = ec::addGoalsCommand(app, goals);
  const CLI::App* fit_cmd = ec::addFitCommand(app, fit);
  const CLI::App* fit_prior_cmd = ec::addFitPriorCommand(app, fit_prior);
  ec::addPathsCommand(app, paths);
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  if (*tracking_cmd) return ec::runTracking(tracking);
  if (*goals_cmd) return ec::runGoals(goals);
  if (*fit_cmd) return ec::runFit(fit);
  if (*fit_prior_cmd) return ec::runFitPrior(fit_prior);
  return ec::runPaths(paths);
}
