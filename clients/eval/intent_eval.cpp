// intent-eval: offline evaluations on recorded data.
//   intent-eval goals --data DIR [--protocol P] [--json]  ETH/UCY scenes under DIR (eth_ucy/)
//   intent-eval goals --trajectories F.csv (--goals G.csv | --discover-goals) [--json]
//   intent-eval fit --data DIR --out params.json          (goals_eval.cpp)
//   intent-eval paths --data DIR [--json]                 (paths_eval.cpp)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clear_mot_report.h"
#include "common/finite_number.h"
#include "goals_eval.h"
#include "intent/data/data_file_error.h"
#include "intent/data/mot_files.h"
#include "intent/data/trajectories.h"
#include "metrics/clear_mot.h"
#include "metrics/error_breakdown.h"
#include "paths_eval.h"
#include "pets_eval.h"
#include "recording_eval.h"
#include "wildtrack_eval.h"

namespace {

using nlohmann::json;

constexpr const char* kUsage =
    "usage: intent-eval tracking --gt GT.txt --hyp HYP.txt [--threshold M] [--json]\n"
    "       intent-eval tracking --pets DIR --setup mono|multi|frames [--tracker ptracking|kalman|ptracking-local]\n"
    "                            [--seed N] [--frames A:B] [--json] [--out HYP.txt] [--no-merge] [--no-split]\n"
    "       intent-eval tracking --wildtrack DIR [--drop P] [--seed N] [--json] [--out HYP.txt]\n"
    "       intent-eval tracking --mcap FILE.mcap --gt GT.txt [--frames-per-second F] [--threshold M] [--json]\n"
    "       intent-eval goals ... | intent-eval fit ... | intent-eval paths ...  (see intent-eval goals --help,\n"
    "                            intent-eval paths --help)\n"
    "tracking: CLEAR MOT of two MOTChallenge 3D files (frame,id,bb_left,bb_top,bb_width,\n"
    "  bb_height,conf,x,y,z; x y in metres), ground-plane distance gate --threshold (default 1 m)\n"
    "  --pets DIR (../shared/data/pets09_s2l1) runs a tracker over PETS09-S2L1 and scores it:\n"
    "  mono = view 1, public ACF detections (score > 50); multi = views 1, 3, 8, keypoint-RCNN\n"
    "  detections (score > 0.5) handed to the tracker together; frames = view 1, people found in\n"
    "  the raw frames img1/ by MOG2 background subtraction, blobs gated by a 1.75 m person's height\n"
    "  at their foot point (--no-merge: keep stacked fragments apart; --no-split: keep blobs several\n"
    "  people wide whole; missing frames are gaps). Only hypotheses inside the ground truth's area\n"
    "  (its bounding rectangle plus 1 m) count; in_view1 also leaves out what view 1, where the\n"
    "  ground truth was annotated, cannot see. --tracker ptracking (the default): a particle\n"
    "  filter per view, their Gaussian mixtures fused into global tracks (also for one view);\n"
    "  kalman: the constant-velocity Kalman baseline; ptracking-local: one view's filter's own\n"
    "  tracks, unfused.\n"
    "  --frames A:B tracks and scores frames A..B only (from nothing at A, as a live session starting\n"
    "  there), to compare with a recording's first_frame..last_frame. --seed N: the particle\n"
    "  filters' seed (default 1). The errors are broken down by what they are: false positives\n"
    "  on a track following an annotated person outside the frames where that person is\n"
    "  annotated, outside view 1's floor, duplicates, displaced tracks, ghosts.\n"
    "  --wildtrack DIR (../shared/data/wildtrack): 7 views' annotated boxes, a filter per view and\n"
    "  global fusion against all views in one Kalman tracker; --drop P drops each box with\n"
    "  probability P (seeded by --seed, default 1).\n"
    "  --mcap FILE: the fused tracks of an intentd recording (/intent/snapshot, live or --reprocess)\n"
    "  against --gt; a snapshot at site time t is frame round(t * F) + 1 (--frames-per-second,\n"
    "  default 7); only frames with a snapshot are scored, hypotheses inside the truth's area.\n";

[[noreturn]] void usageError(const std::string& problem) {
  std::fprintf(stderr, "intent-eval: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

// An option's value that must be a positive number (unit named in the message).
double positiveOption(const std::string& option, const std::string& text, const char* unit) {
  const auto v = intent::toFiniteNumber(text);
  if (!v || !(*v > 0.0)) usageError(option + " needs a positive number" + unit + ", got '" + text + "'");
  return *v;
}

int runTracking(int argc, char** argv) {
  std::optional<std::string> gt, hyp, pets, setup, out_path, wildtrack, drop, seed, mcap, frames;
  intent::eval_cli::RecordingEvalParams recording;
  std::string tracker = "ptracking";  // the product; kalman is the baseline it must beat
  bool as_json = false;
  intent::metrics::ClearMotParams params;
  intent::vision::BackgroundDetectorParams detector;
  intent::eval_cli::PTrackingParams ptracking;  // the defaults, but for --seed
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--gt") gt = value();
    else if (arg == "--hyp") hyp = value();
    else if (arg == "--pets") pets = value();
    else if (arg == "--wildtrack") wildtrack = value();
    else if (arg == "--mcap") mcap = value();
    else if (arg == "--drop") drop = value();
    else if (arg == "--seed") seed = value();
    else if (arg == "--setup") setup = value();
    else if (arg == "--frames") frames = value();
    else if (arg == "--out") out_path = value();
    else if (arg == "--tracker") tracker = value();
    else if (arg == "--json") as_json = true;
    else if (arg == "--no-merge") detector.merge_fragments = false;
    else if (arg == "--no-split") detector.split_wide = false;
    else if (arg == "--threshold") {
      params.threshold_m = positiveOption(arg, value(), " of metres");
    } else if (arg == "--frames-per-second") {
      recording.frames_per_second = positiveOption(arg, value(), "");
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else usageError("unknown argument '" + arg + "'");
  }
  if (mcap) {
    if (!gt || hyp || pets || wildtrack) usageError("--mcap goes with --gt only");
    recording.threshold_m = params.threshold_m;
    return intent::eval_cli::reportRecordingEval(*mcap, *gt, recording, as_json);
  }
  if (recording.frames_per_second != intent::eval_cli::RecordingEvalParams{}.frames_per_second)
    usageError("--frames-per-second goes with --mcap");
  if (wildtrack) {
    if (pets || gt || hyp) usageError("--wildtrack goes alone, without --pets, --gt or --hyp");
    if (!std::filesystem::is_directory(*wildtrack)) usageError("no such folder: " + *wildtrack);
    try {
      return intent::eval_cli::reportWildtrack(*wildtrack, intent::eval_cli::wildtrackParams(drop, seed, params.threshold_m), as_json,
                                               out_path);
    } catch (const std::invalid_argument& e) {
      usageError(e.what());
    }
  }
  if (drop) usageError("--drop goes with --wildtrack");
  if (frames && !pets) usageError("--frames goes with --pets");
  intent::eval_cli::FrameRange range;
  if (frames) {
    const auto colon = frames->find(':');
    char* end = nullptr;
    range.first = std::strtoll(frames->c_str(), &end, 10);
    if (colon == std::string::npos || end != frames->c_str() + colon) usageError("--frames needs A:B (frame numbers), got '" + *frames + "'");
    range.last = std::strtoll(frames->c_str() + colon + 1, &end, 10);
    if (*end != '\0' || colon + 1 == frames->size()) usageError("--frames needs A:B (frame numbers), got '" + *frames + "'");
  }
  if (seed && !pets) usageError("--seed goes with --wildtrack or --pets");
  if (pets.has_value() == (gt.has_value() || hyp.has_value()))
    usageError("tracking needs either --gt and --hyp, or --pets and --setup");
  if (!pets && (!gt || !hyp)) usageError("tracking needs --gt and --hyp");
  if (pets) {
    if (!setup) usageError("--pets needs --setup mono|multi|frames");
    if (*setup != "mono" && *setup != "multi" && *setup != "frames")
      usageError("unknown setup '" + *setup + "' (mono, multi or frames)");
    if (*setup != "frames" && (!detector.merge_fragments || !detector.split_wide))
      usageError("--no-merge and --no-split go with --setup frames");
    if (tracker != "kalman" && tracker != "ptracking" && tracker != "ptracking-local")
      usageError("unknown tracker '" + tracker + "' (kalman, ptracking or ptracking-local)");
    if (tracker == "ptracking-local" && *setup == "multi") usageError("ptracking-local is one view's own tracks: not with --setup multi");
    if (!std::filesystem::is_directory(*pets)) usageError("no such folder: " + *pets);
    if (seed) {
      char* end = nullptr;
      ptracking.local.seed = std::strtoull(seed->c_str(), &end, 10);
      if (end == seed->c_str() || *end != '\0' || (*seed)[0] == '-')
        usageError("--seed needs a non-negative integer, got '" + *seed + "'");
    }
  }
  intent::metrics::ClearMotResult r, r_view1;
  intent::eval_cli::PetsRun run;
  intent::metrics::ErrorBreakdown breakdown;
  try {
    if (pets) {
      run = intent::eval_cli::runPets(*pets, *setup, tracker, out_path, detector, ptracking, range);
      std::vector<intent::metrics::FrameMatching> matching;
      r = intent::metrics::evaluateClearMot(run.frames, params, &matching);
      breakdown = intent::metrics::breakDownErrors(run.frames, matching, run.footprints);
      r_view1 = intent::metrics::evaluateClearMot(run.frames_in_view1, params);
    } else {
      const auto truth = intent::data::readMot3d(*gt);
      const auto hypotheses = intent::data::readMot3d(*hyp);
      r = intent::metrics::evaluateClearMot(intent::data::alignFrames(truth, *gt, hypotheses, *hyp), params);
    }
  } catch (const intent::data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {  // a --frames range outside the ground truth
    usageError(e.what());
  }
  const auto summary = [&](const intent::metrics::ClearMotResult& r) {
    return intent::eval_cli::clearMotJson(r, params.threshold_m);
  };
  if (as_json) {
    json out = summary(r);
    if (pets) {
      out["in_view1"] = summary(r_view1);
      out["setup"] = *setup;
      out["tracker"] = tracker;
      out["area"] = run.area;
      out["tracker_fps"] = run.tracker_fps;
      out["seed"] = ptracking.local.seed;
      if (!run.frames.empty()) out["frames_scored"] = json::array({run.frames.front().number, run.frames.back().number});
      const auto counted = [](const intent::metrics::ErrorCount& c) { return json{{"total", c.total}, {"by_views", c.by_views}}; };
      out["breakdown"] = {{"fp_unannotated_span", counted(breakdown.fp_unannotated_span)},
                          {"fp_outside_view1", counted(breakdown.fp_outside_annotated)},
                          {"fp_duplicate", counted(breakdown.fp_duplicate)},
                          {"fp_displaced", counted(breakdown.fp_displaced)},
                          {"fp_far", counted(breakdown.fp_far)},
                          {"fn_displaced", counted(breakdown.fn_displaced)},
                          {"fn_missed", counted(breakdown.fn_missed)}};
      if (*setup == "frames") {
        out["detector_fps"] = run.detector_fps;
        out["missing_frames"] = run.missing_frames;
      }
    }
    std::cout << out.dump() << "\n";
    return 0;
  }
  if (pets)
    std::printf("PETS09-S2L1, setup %s, tracker %s: %.0f frames per second; counted area %s\n", setup->c_str(),
                tracker.c_str(), run.tracker_fps, run.area.c_str());
  if (pets && *setup == "frames") {
    std::string missing;
    for (auto f : run.missing_frames) missing.append(" ").append(std::to_string(f));
    std::printf("detection from frames: %.1f frames per second (reading and MOG2); missing frames (no detections):%s\n",
                run.detector_fps, missing.empty() ? " none" : missing.c_str());
  }
  std::printf("%zu frames, %zu ground-truth objects, %zu trajectories, gate %.2f m\n", r.frames, r.ground_truth,
              r.truth_trajectories, params.threshold_m);
  intent::eval_cli::printClearMot(r);
  if (pets) {
    const auto row = [](const char* what, const intent::metrics::ErrorCount& c) {
      std::string views;
      for (const std::size_t n : c.by_views) views.append(" ").append(std::to_string(n));
      std::printf("    %-62s %5zu  (seen by 0..%zu views:%s)\n", what, c.total, c.by_views.size() - 1, views.c_str());
    };
    std::printf("  where the errors are (\"near\": within 2 m):\n");
    row("FP following an annotated person outside their annotated frames", breakdown.fp_unannotated_span);
    row("other FP outside view 1's floor (nobody annotated there)", breakdown.fp_outside_annotated);
    row("other FP in view 1, near a tracked person (duplicate)", breakdown.fp_duplicate);
    row("other FP in view 1, near an untracked person (displaced track)", breakdown.fp_displaced);
    row("other FP in view 1, near nobody (ghost or unannotated)", breakdown.fp_far);
    row("FN with a hypothesis near (displaced track)", breakdown.fn_displaced);
    row("FN with no hypothesis near (missed)", breakdown.fn_missed);
  }
  if (pets)
    std::printf("  within view 1's field of view too (where the ground truth was annotated): MOTA %.1f %%  MOTP %.1f %%  FP %zu  FN %zu  ID switches %zu\n",
                100.0 * r_view1.mota, r_view1.motp, r_view1.false_positives, r_view1.false_negatives, r_view1.id_switches);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) usageError("which evaluation? (tracking or goals)");
  const std::string what = argv[1];
  if (what == "goals") return intent::eval_cli::runGoals(argc, argv);
  if (what == "fit") return intent::eval_cli::runFit(argc, argv);
  if (what == "paths") return intent::eval_cli::runPaths(argc, argv);
  if (what == "tracking") return runTracking(argc, argv);
  if (what == "--help" || what == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  usageError("unknown evaluation '" + what + "'");
}
