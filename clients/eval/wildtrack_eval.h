#pragma once
// `intent-eval tracking --wildtrack DIR`: the tracker, with the PETS defaults, on a second site.
// WILDTRACK's boxes are annotations, i.e. perfect detections; dropping each with a probability
// makes the check exercise missed detections as well. Two trackers on the same boxes:
//   fusion  one LocalTracker per view, their beliefs fused by GlobalFusion (the design);
//   naive   every view's foot points handed to one KalmanTracker (what fusion has to beat).
// Both are scored against the annotated ground positions with CLEAR MOT.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "metrics/clear_mot.h"
#include "ptracking_params.h"

namespace intent::eval_cli {

struct WildtrackEvalParams {
  double drop_probability = 0.0;  // each visible box is dropped with this probability, 0..1
  std::uint64_t seed = 1;         // of the drops (std::mt19937_64): the same seed, the same boxes
  double threshold_m = 1.0;       // CLEAR MOT gate
  // Hypotheses are counted inside the annotated grid (X -3..9 m, Y -9..27 m) plus this margin:
  // nobody outside the grid is annotated, so a track there is not evidence of a false positive.
  double area_margin_m = 1.0;
  PTrackingParams ptracking{};  // the same defaults as on PETS
};

struct WildtrackRun {
  metrics::ClearMotResult fusion, naive;
  double fusion_fps = 0.0, naive_fps = 0.0;  // steps per second, tracking alone
  std::size_t steps = 0, boxes_kept = 0, boxes_dropped = 0;
  std::vector<metrics::Frame> fusion_frames;  // what was scored: the fused tracks inside the area
};

// Throws intent::data::DataFileError for a bad or missing file.
WildtrackRun runWildtrack(const std::string& dir, const WildtrackEvalParams& params);

// Runs and prints (a table, or one JSON object); the exit status: 0, or 1 for a bad data file or
// an unwritable out_path. out_path: the fused tracks as MOTChallenge 3D rows
// (frame,id,-1,-1,-1,-1,1,x,y,0), as --pets --out writes them.
int reportWildtrack(const std::string& dir, const WildtrackEvalParams& params, bool as_json,
                    const std::optional<std::string>& out_path = std::nullopt);

}  // namespace intent::eval_cli
