#pragma once
// Where a tracker's CLEAR MOT errors come from, when the ground truth was annotated in one view
// (PETS09-S2L1: view 1) but the tracker watches more floor than that view does.
//
// A false positive (a hypothesis no truth matched) is
//   unannotated_span   on a track that follows an annotated person (the truth it is matched to in
//                      most of its matched frames), in a frame before that person's annotation
//                      starts or after it ends: the tracker is following somebody real whom the
//                      ground truth does not annotate there (yet, or any more);
// else, by where it is:
//   outside_annotated  outside the annotated view's floor: nobody there could have been annotated,
//                      so it may be a real person as well as a ghost;
//   duplicate          inside, within near_m of a truth another hypothesis matched: a second
//                      track on somebody tracked (e.g. one view's calibration error);
//   displaced          inside, within near_m of a truth nobody matched: the person's own track,
//                      more than the gate away (one misplaced track costs a FP and a FN);
//   far                inside, farther than near_m from every truth: a ghost, or someone the
//                      annotation left out.
// A false negative (a truth no hypothesis matched) is displaced (a hypothesis no truth matched
// lies within near_m: its track is there, too far off) or missed (nobody's track is, or only
// other people's). Each count is also split by how many cameras see the place (0, 1, 2, ...).

#include <cstddef>
#include <vector>

#include "geometry/vec2.h"
#include "metrics/clear_mot.h"

namespace intent::metrics {

struct ErrorBreakdownParams {
  double near_m = 2.0;  // "close to a person": twice the usual 1 m CLEAR MOT gate
};

struct ErrorCount {
  std::size_t total = 0;
  std::vector<std::size_t> by_views;  // [k]: at places k cameras see
};

struct ErrorBreakdown {
  ErrorCount fp_unannotated_span, fp_outside_annotated, fp_duplicate, fp_displaced, fp_far;
  ErrorCount fn_displaced, fn_missed;
};

// frames and matching from evaluateClearMot; footprints: every camera's floor, the annotated
// view first.
ErrorBreakdown breakDownErrors(const std::vector<Frame>& frames, const std::vector<FrameMatching>& matching,
                               const std::vector<std::vector<Vec2>>& footprints,
                               const ErrorBreakdownParams& params = {});

}  // namespace intent::metrics
