#pragma once
// intent-eval tracking: CLEAR MOT of two MOT 3D files, of a tracker over PETS09-S2L1 (--pets),
// over WILDTRACK (--wildtrack) or of an intentd recording (--mcap). The command's options are
// declared here, beside the code that runs it; intent_eval.cpp only assembles the commands.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "metrics/clear_mot.h"
#include "recording_eval.h"
#include "vision/background_detector.h"

namespace intent::eval_cli {

// What the command line gave (defaults: as documented in the option's help).
struct TrackingOptions {
  std::string gt, hyp, pets, setup, wildtrack, mcap, frames, out_path;
  std::string seeds;                  // --seeds: comma-separated, instead of --seed
  std::string tracker = "ptracking";  // the product; kalman is the baseline it must beat
  double drop_probability = 0.0;      // --wildtrack's boxes dropped, 0..1
  std::uint64_t seed = 1;             // the particle filters' (and with --wildtrack the drops')
  bool as_json = false, no_merge = false, no_split = false;
  metrics::ClearMotParams clear_mot{};
  RecordingEvalParams recording{};
  CLI::App* command = nullptr;  // the subcommand, to ask which options were given
  bool given(const std::string& option) const { return command->count(option) > 0; }
};

// Adds the `tracking` subcommand and its options (filling `options`) to app.
CLI::App* addTrackingCommand(CLI::App& app, TrackingOptions& options);

// Runs it; the exit code: 0, 1 for a bad data file, 2 for a bad command line.
int runTracking(const TrackingOptions& options);

}  // namespace intent::eval_cli
