#pragma once
// Identities as an annotation made in one view gives them. PETS09-S2L1's ground truth was
// annotated in view 1 and numbers a person anew each time they come back into view 1; the
// multi-camera tracker keeps following them through views 3 and 8 while they are out of it, so
// one track covers two ground-truth identities and IDF1 counts the second stay as an identity
// error. renumberStays makes a track's return to the annotated view, after it was reported
// elsewhere for long enough, a new hypothesis identity, so identity can also be read on the
// annotation's own terms. It is a reading of the output for scoring, reported beside the plain
// figures; the tracker never sees it.

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/vec2.h"
#include "metrics/clear_mot.h"

namespace intent::metrics {

struct AnnotatedIdentityParams {
  // Reports outside the annotated view, in a row, after which a return is a new person
  // (7 = 1 s at PETS09-S2L1's 7 frames a second).
  std::int64_t min_frames_away = 7;
};

// frames: in frame order, as evaluateClearMot takes them. annotated_view: the ground polygon of
// the view the annotation was made in. Returns the frames with each hypothesis id replaced by
// id * stride + k for its k-th stay in the annotated view (k from 0), stride the smallest power
// of ten above every track's number of stays. Frames where a track is not reported neither end
// nor continue an absence (an occlusion keeps the annotation's identity, and the tracker's).
// Throws std::invalid_argument for min_frames_away < 1.
std::vector<Frame> renumberStays(std::vector<Frame> frames, std::span<const Vec2> annotated_view,
                                 const AnnotatedIdentityParams& params = {});

}  // namespace intent::metrics
