#pragma once
// intent-eval goals and intent-eval fit: each command's options declared beside the code that
// runs it (intent_eval.cpp only assembles the commands).

#include <string>

#include <CLI/CLI.hpp>

#include "eval/goal_evaluation.h"

namespace intent::eval_cli {

// What `goals` was given (defaults: as documented in the option's help).
struct GoalsOptions {
  std::string data_dir, trajectories, goals_file, params_file, protocol, posteriors_file;
  bool discover = false, as_json = false, dedupe = false;
  eval::GoalEvalParams eval{};  // --max-goal-distance
  CLI::App* command = nullptr;  // the subcommand, to ask which options were given
  bool given(const std::string& option) const { return command->count(option) > 0; }
};

struct FitOptions {
  std::string data_dir, out_path;
};

// Add the subcommand and its options (filling the options struct) to app.
CLI::App* addGoalsCommand(CLI::App& app, GoalsOptions& options);
CLI::App* addFitCommand(CLI::App& app, FitOptions& options);

// Run it; the exit code: 0, 1 for a bad or unwritable file, 2 for a bad command line.
int runGoals(const GoalsOptions& options);
int runFit(const FitOptions& options);

}  // namespace intent::eval_cli
