#include "tracking_eval.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "clear_mot_report.h"
#include "intent/cli/cli.h"
#include "intent/data/data_file_error.h"
#include "intent/data/mot_files.h"
#include "intent/data/trajectories.h"
#include "metrics/error_breakdown.h"
#include "pets_eval.h"
#include "seed_summary.h"
#include "wildtrack_eval.h"

namespace intent::eval_cli {

namespace {

using nlohmann::json;

constexpr const char* kTrackingFooter =
    "CLEAR MOT of two MOTChallenge 3D files (frame,id,bb_left,bb_top,bb_width,\n"
    "  bb_height,conf,x,y,z; x y in metres), ground-plane distance gate --threshold (default 1 m)\n"
    "  --pets DIR (../shared/data/pets09_s2l1) runs a tracker over PETS09-S2L1 and scores it:\n"
    "  mono = view 1, public ACF detections (score > 50); multi = views 1, 3, 8, keypoint-RCNN\n"
    "  detections (score > 0.5) handed to the tracker together; frames = view 1, people found in\n"
    "  the raw frames img1/ by MOG2 background subtraction, blobs gated by a 1.75 m person's height\n"
    "  at their foot point (--no-merge: keep stacked fragments apart; --no-split: keep blobs several\n"
    "  people wide whole; missing frames are gaps). Only hypotheses inside the ground truth's area\n"
    "  (its bounding rectangle plus 1 m) count; in_view1 also leaves out what view 1, where the\n"
    "  ground truth was annotated, cannot see; annotated_identities scores every hypothesis but\n"
    "  numbers a track's return to view 1 after over 1 s away as a new identity, as the ground\n"
    "  truth numbers people who come back into view 1. --tracker ptracking (the default): a particle\n"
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
    "  probability P; --seed N seeds the drops and the particle filters (default 1).\n"
    "  --seeds 1,2,3 (instead of --seed, with --pets or --wildtrack): the run at each seed, and the\n"
    "  mean, least and greatest of every figure over them (one seed is one draw of the filters).\n"
    "  --mcap FILE: the fused tracks of an intentd recording (/intent/snapshot, live or --reprocess)\n"
    "  against --gt; a snapshot at site time t is frame round(t * F) + 1 (--frames-per-second,\n"
    "  default 7); only frames with a snapshot are scored, hypotheses inside the truth's area.";

// --frames A:B, both MOTChallenge frame numbers; nullopt when the text is not of that form.
std::optional<FrameRange> frameRange(const std::string& text) {
  FrameRange range;
  const auto colon = text.find(':');
  char* end = nullptr;
  range.first = std::strtoll(text.c_str(), &end, 10);
  if (colon == std::string::npos || end != text.c_str() + colon) return std::nullopt;
  range.last = std::strtoll(text.c_str() + colon + 1, &end, 10);
  if (*end != '\0' || colon + 1 == text.size()) return std::nullopt;
  return range;
}

CLI::Validator frameRangeText() {
  return CLI::Validator(
      [](std::string& text) {
        return frameRange(text) ? std::string() : "needs A:B (frame numbers), got '" + text + "'";
      },
      "A:B");
}

// The rules between option values (the rest are the options' excludes / needs / checks).
std::optional<std::string> commandProblem(const TrackingOptions& o) {
  const bool pets = o.given("--pets"), wildtrack = o.given("--wildtrack"), mcap = o.given("--mcap");
  if (o.given("--seed") && !pets && !wildtrack) return "--seed goes with --wildtrack or --pets";
  if (o.given("--seeds") && !pets && !wildtrack) return "--seeds goes with --wildtrack or --pets";
  if (o.given("--seeds") && o.tracker == "kalman") return "--seeds: the kalman baseline draws nothing at random";
  if (!pets && !wildtrack && !mcap && (!o.given("--gt") || !o.given("--hyp")))
    return "tracking needs either --gt and --hyp, or --pets and --setup (or --wildtrack, or --mcap and --gt)";
  if ((o.no_merge || o.no_split) && o.setup != "frames") return "--no-merge and --no-split go with --setup frames";
  if (o.tracker == "ptracking-local" && o.setup == "multi")
    return "ptracking-local is one view's own tracks: not with --setup multi";
  return std::nullopt;
}

struct TrackingScores {
  metrics::ClearMotResult all, in_view1, annotated_identities;
  PetsRun run;
  metrics::ErrorBreakdown breakdown;
};

// Throws data::DataFileError, std::invalid_argument (a --frames range outside the ground truth).
TrackingScores scorePets(const TrackingOptions& o) {
  vision::BackgroundDetectorParams detector;
  detector.merge_fragments = !o.no_merge;
  detector.split_wide = !o.no_split;
  PTrackingParams ptracking;  // the defaults, but for --seed
  ptracking.local.seed = o.seed;
  const FrameRange range = o.given("--frames") ? *frameRange(o.frames) : FrameRange{};
  const std::optional<std::string> out_path = o.given("--out") ? std::optional(o.out_path) : std::nullopt;
  TrackingScores s;
  s.run = runPets(o.pets, o.setup, o.tracker, out_path, detector, ptracking, range);
  std::vector<metrics::FrameMatching> matching;
  s.all = metrics::evaluateClearMot(s.run.frames, o.clear_mot, &matching);
  s.breakdown = metrics::breakDownErrors(s.run.frames, matching, s.run.footprints);
  s.in_view1 = metrics::evaluateClearMot(s.run.frames_in_view1, o.clear_mot);
  s.annotated_identities = metrics::evaluateClearMot(s.run.frames_annotated_identities, o.clear_mot);
  return s;
}

TrackingScores scoreFiles(const TrackingOptions& o) {
  const auto truth = data::readMot3d(o.gt);
  const auto hypotheses = data::readMot3d(o.hyp);
  TrackingScores s;
  s.all = metrics::evaluateClearMot(data::alignFrames(truth, o.gt, hypotheses, o.hyp), o.clear_mot);
  return s;
}

void printJson(const TrackingOptions& o, const TrackingScores& s) {
  const auto summary = [&](const metrics::ClearMotResult& r) { return clearMotJson(r, o.clear_mot.threshold_m); };
  json out = summary(s.all);
  if (o.given("--pets")) {
    out["in_view1"] = summary(s.in_view1);
    out["annotated_identities"] = summary(s.annotated_identities);
    out["setup"] = o.setup;
    out["tracker"] = o.tracker;
    out["area"] = s.run.area;
    out["tracker_fps"] = s.run.tracker_fps;
    out["seed"] = o.seed;
    if (!s.run.frames.empty())
      out["frames_scored"] = json::array({s.run.frames.front().number, s.run.frames.back().number});
    const auto counted = [](const metrics::ErrorCount& c) {
      return json{{"total", c.total}, {"by_views", c.by_views}};
    };
    const metrics::ErrorBreakdown& b = s.breakdown;
    out["breakdown"] = {{"fp_unannotated_span", counted(b.fp_unannotated_span)},
                        {"fp_outside_view1", counted(b.fp_outside_annotated)},
                        {"fp_duplicate", counted(b.fp_duplicate)},
                        {"fp_displaced", counted(b.fp_displaced)},
                        {"fp_far", counted(b.fp_far)},
                        {"fn_displaced", counted(b.fn_displaced)},
                        {"fn_missed", counted(b.fn_missed)}};
    if (o.setup == "frames") {
      out["detector_fps"] = s.run.detector_fps;
      out["missing_frames"] = s.run.missing_frames;
    }
  }
  std::cout << out.dump() << "\n";
}

void printBreakdown(const metrics::ErrorBreakdown& breakdown) {
  const auto row = [](const char* what, const metrics::ErrorCount& c) {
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

void printText(const TrackingOptions& o, const TrackingScores& s) {
  const bool pets = o.given("--pets");
  const metrics::ClearMotResult& r = s.all;
  if (pets)
    std::printf("PETS09-S2L1, setup %s, tracker %s: %.0f frames per second; counted area %s\n", o.setup.c_str(),
                o.tracker.c_str(), s.run.tracker_fps, s.run.area.c_str());
  if (pets && o.setup == "frames") {
    std::string missing;
    for (auto f : s.run.missing_frames) missing.append(" ").append(std::to_string(f));
    std::printf("detection from frames: %.1f frames per second (reading and MOG2); missing frames (no detections):%s\n",
                s.run.detector_fps, missing.empty() ? " none" : missing.c_str());
  }
  std::printf("%zu frames, %zu ground-truth objects, %zu trajectories, gate %.2f m\n", r.frames, r.ground_truth,
              r.truth_trajectories, o.clear_mot.threshold_m);
  printClearMot(r);
  if (!pets) return;
  printBreakdown(s.breakdown);
  const metrics::ClearMotResult& v = s.in_view1;
  std::printf(
      "  within view 1's field of view too (where the ground truth was annotated): MOTA %.1f %%  MOTP %.1f %%  FP %zu  "
      "FN %zu  ID switches %zu\n",
      100.0 * v.mota, v.motp, v.false_positives, v.false_negatives, v.id_switches);
  const metrics::ClearMotResult& a = s.annotated_identities;
  std::printf(
      "  with the annotation's identities (a track back in view 1 after over 1 s away is a new person): IDF1 %.1f %%  "
      "MOTA %.1f %%  ID switches %zu\n",
      100.0 * a.idf1, 100.0 * a.mota, a.id_switches);
}

WildtrackEvalParams wildtrackParams(const TrackingOptions& o) {
  WildtrackEvalParams params;
  params.drop_probability = o.drop_probability;
  params.seed = o.seed;
  params.ptracking.local.seed = o.seed;  // the filters' too, as with --pets
  params.threshold_m = o.clear_mot.threshold_m;
  return params;
}

int runWildtrackCommand(const TrackingOptions& o) {
  const WildtrackEvalParams params = wildtrackParams(o);
  const std::optional<std::string> out_path = o.given("--out") ? std::optional(o.out_path) : std::nullopt;
  try {
    return reportWildtrack(o.wildtrack, params, o.as_json, out_path);
  } catch (const std::invalid_argument& e) {
    return cli::refuse("intent-eval", e.what());
  }
}

// --seeds: the same run at each seed, then the spread.
int runSeedsCommand(const TrackingOptions& o) {
  const bool wildtrack = o.given("--wildtrack");
  const std::vector<std::uint64_t> seeds = parseSeeds(o.seeds).value_or(std::vector<std::uint64_t>{});
  std::vector<SeedRun> runs;
  try {
    for (const std::uint64_t seed : seeds) {
      TrackingOptions one = o;
      one.seed = seed;
      runs.push_back({seed, wildtrack ? runWildtrack(o.wildtrack, wildtrackParams(one)).fusion : scorePets(one).all});
    }
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {  // a --frames range outside the ground truth
    return cli::refuse("intent-eval", e.what());
  }
  if (o.as_json) {
    json out = seedSummaryJson(runs, o.clear_mot.threshold_m);
    out["dataset"] = wildtrack ? "wildtrack" : "pets09_s2l1";
    if (!wildtrack) out["setup"] = o.setup;
    out["tracker"] = o.tracker;
    std::cout << out.dump() << "\n";
  } else {
    if (wildtrack) std::printf("WILDTRACK, fusion (filter per view), drop %.2f\n", o.drop_probability);
    else std::printf("PETS09-S2L1, setup %s, tracker %s\n", o.setup.c_str(), o.tracker.c_str());
    printSeedSummary(runs);
  }
  return 0;
}

}  // namespace

CLI::App* addTrackingCommand(CLI::App& app, TrackingOptions& o) {
  CLI::App* cmd = app.add_subcommand("tracking", "CLEAR MOT of a tracker's output against ground truth");
  o.command = cmd;
  cmd->footer(kTrackingFooter);
  auto* gt = cmd->add_option("--gt", o.gt, "ground truth, MOTChallenge 3D (GT.txt)")->check(cli::nonEmpty());
  auto* hyp = cmd->add_option("--hyp", o.hyp, "hypotheses, MOTChallenge 3D (HYP.txt)")->check(cli::nonEmpty());
  cmd->add_option("--threshold", o.clear_mot.threshold_m, "ground-plane gate (m)")
      ->check(cli::positive())
      ->capture_default_str();
  auto* pets = cmd->add_option("--pets", o.pets, "the PETS09-S2L1 folder")
                   ->check(CLI::ExistingDirectory)
                   ->excludes(gt)
                   ->excludes(hyp);
  auto* setup = cmd->add_option("--setup", o.setup, "PETS views and detections")
                    ->check(CLI::IsMember({"mono", "multi", "frames"}));
  setup->needs(pets);
  pets->needs(setup);
  cmd->add_option("--tracker", o.tracker, "with --pets")
      ->check(CLI::IsMember({"ptracking", "kalman", "ptracking-local"}))
      ->capture_default_str()
      ->needs(pets);
  cmd->add_option("--frames", o.frames, "with --pets: track and score frames A..B only")
      ->check(frameRangeText())
      ->needs(pets);
  cmd->add_flag("--no-merge", o.no_merge, "with --setup frames: keep stacked fragments apart");
  cmd->add_flag("--no-split", o.no_split, "with --setup frames: keep blobs several people wide whole");
  auto* wildtrack = cmd->add_option("--wildtrack", o.wildtrack, "the WILDTRACK folder")
                        ->check(CLI::ExistingDirectory)
                        ->excludes(pets)
                        ->excludes(gt)
                        ->excludes(hyp);
  cmd->add_option("--drop", o.drop_probability, "with --wildtrack: each box dropped with this probability")
      ->check(cli::nonNegative())
      ->check(CLI::Range(0.0, 1.0))
      ->needs(wildtrack);
  auto* seed = cmd->add_option("--seed", o.seed, "with --pets or --wildtrack (default 1)")->check(cli::digits());
  cmd->add_option("--seeds", o.seeds, "with --pets or --wildtrack: several seeds, each and their mean (1,2,3)")
      ->check(CLI::Validator(
          [](std::string& text) {
            return parseSeeds(text) ? std::string() : "needs distinct seeds separated by commas, got '" + text + "'";
          },
          "S1,S2,..."))
      ->excludes(seed);
  cmd->add_option("--out", o.out_path, "with --pets or --wildtrack: write the scored hypotheses (MOT 3D)")
      ->check(cli::nonEmpty())
      ->excludes("--seeds");
  auto* mcap = cmd->add_option("--mcap", o.mcap, "an intentd recording, scored against --gt")
                   ->check(cli::nonEmpty())
                   ->needs(gt)
                   ->excludes(hyp)
                   ->excludes(pets)
                   ->excludes(wildtrack);
  cmd->add_option("--frames-per-second", o.recording.frames_per_second, "with --mcap: the site's camera rate")
      ->check(cli::positive())
      ->capture_default_str()
      ->needs(mcap);
  cmd->add_flag("--json", o.as_json, "one JSON object instead of tables");
  return cmd;
}

int runTracking(const TrackingOptions& o) {
  if (const auto problem = commandProblem(o)) return cli::refuse("intent-eval", *problem);
  if (o.given("--mcap")) {
    RecordingEvalParams recording = o.recording;
    recording.threshold_m = o.clear_mot.threshold_m;
    return reportRecordingEval(o.mcap, o.gt, recording, o.as_json);
  }
  if (o.given("--seeds")) return runSeedsCommand(o);
  if (o.given("--wildtrack")) return runWildtrackCommand(o);
  TrackingScores scores;
  try {
    scores = o.given("--pets") ? scorePets(o) : scoreFiles(o);
  } catch (const data::DataFileError& e) {
    std::fprintf(stderr, "intent-eval: %s\n", e.what());
    return 1;
  } catch (const std::invalid_argument& e) {  // a --frames range outside the ground truth
    return cli::refuse("intent-eval", e.what());
  }
  if (o.as_json) printJson(o, scores);
  else printText(o, scores);
  return 0;
}

}  // namespace intent::eval_cli
