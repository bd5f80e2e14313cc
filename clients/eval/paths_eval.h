#pragma once
// intent-eval paths: the trajectory-forecasting benchmark on the five ETH/UCY scenes. The
// command's options are declared here, beside the code that runs it.

#include <string>

#include <CLI/CLI.hpp>

namespace intent::eval_cli {

struct PathsOptions {
  std::string data_dir, params_file, protocol, windows = "full";
  bool as_json = false;
  CLI::App* command = nullptr;  // the subcommand, to ask which options were given
  bool given(const std::string& option) const { return command->count(option) > 0; }
};

// Adds the `paths` subcommand and its options (filling `options`) to app.
CLI::App* addPathsCommand(CLI::App& app, PathsOptions& options);

// Runs it; the exit code: 0, 1 for a bad data file, 2 for a bad command line.
int runPaths(const PathsOptions& options);

}  // namespace intent::eval_cli
