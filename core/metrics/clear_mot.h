#pragma once
// CLEAR MOT and identity metrics for multi-object tracking on the ground plane, with the
// MOTChallenge matching rules:
//   - per frame, a ground-truth object keeps last frame's hypothesis if it is still within the
//     gate; the rest are matched by minimum total distance (Hungarian), pairs beyond the gate
//     never;
//   - an identity switch is a ground-truth object matched to a different hypothesis than the
//     last one it was matched to, in any earlier frame.
// MOTA = 1 - (FN + FP + IDSW) / GT; MOTP in the paper's form (1 - mean matched distance /
// threshold) x 100; IDF1 from the global trajectory matching that maximises identity true
// positives; MT / ML: ground-truth trajectories matched in >= 80 % / <= 20 % of their frames.

#include <cstdint>
#include <vector>

#include "geometry/vec2.h"

namespace intent::metrics {

struct FrameObject {
  std::int64_t id;
  Vec2 position;  // m, ground plane
};

struct Frame {
  std::int64_t number;
  std::vector<FrameObject> truth;
  std::vector<FrameObject> hypotheses;
};

struct ClearMotParams {
  double threshold_m = 1.0;  // gate: matched pairs are at most this far apart
};

struct ClearMotResult {
  std::size_t frames = 0;
  std::size_t ground_truth = 0;  // GT objects summed over frames
  std::size_t matches = 0;
  std::size_t false_positives = 0;
  std::size_t false_negatives = 0;
  std::size_t id_switches = 0;
  double distance_sum_m = 0.0;  // over matches
  double mota = 0.0;            // fraction (x100 for percent)
  double motp = 0.0;            // percent, the paper's form
  double idf1 = 0.0;            // fraction
  std::size_t mostly_tracked = 0;
  std::size_t partially_tracked = 0;
  std::size_t mostly_lost = 0;
  std::size_t truth_trajectories = 0;
};

// One frame's pairs: for each ground-truth object (in the frame's order), the index of the
// hypothesis matched to it, -1 for a miss. What the counts were made of, to break errors down.
struct FrameMatching {
  std::vector<int> truth_to_hypothesis;
};

// frames must be in increasing frame order; ids must be unique within a frame's truth and
// within its hypotheses (std::invalid_argument otherwise). With `matching`, it also receives
// every frame's pairs, one entry per frame.
ClearMotResult evaluateClearMot(const std::vector<Frame>& frames, const ClearMotParams& params = {},
                                std::vector<FrameMatching>* matching = nullptr);

}  // namespace intent::metrics
