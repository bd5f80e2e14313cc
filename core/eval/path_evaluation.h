#pragma once
// The trajectory-forecasting benchmark protocol on one recording: windows of `observed`
// + `predicted` samples of a person (WindowRule says which), ADE (mean displacement over the
// predicted steps the window holds) and FDE (the last of them), in metres, for constant velocity (the last observed
// displacement, extrapolated) and the product's predicted path (inference::InferenceStage, intentd's inference
// tick, replayed over the whole recording at every frame, everyone an agent: GoalInference, then the served
// joint HRVO rollout of core/inference/prediction.h).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "eval/trajectory.h"
#include "inference/goal_inference.h"
#include "inference/prediction.h"

namespace intent::eval {

// Which windows of a person are scored.
enum class WindowRule {
  // Every run of observed + predicted consecutive stamps of the recording at which the person
  // is present (stride 1): the Social-GAN protocol's full windows.
  kFull,
  // Per person, their samples in time order: from every start (stride 1) the next
  // min(observed + predicted, remaining) samples, kept when they hold at least
  // observed + min_predicted; the errors only over the future samples the window holds. The
  // rule of Schöller et al.'s evaluation (RA-L 2020, "What the constant velocity model can
  // teach us..."), whose constant-velocity figures it reproduces; the last windows of each
  // track, short and close to the end, count too.
  kPartial,
};

struct PathEvalParams {
  WindowRule windows = WindowRule::kFull;
  std::size_t min_predicted = 2;  // kPartial: the fewest future samples a window may hold
  std::size_t observed = 8;       // samples (3.2 s at 2.5 fps)
  std::size_t predicted = 12;     // samples (4.8 s)
  double step_s = 0.4;            // the recording's sample spacing; windows need it exactly
  // Only windows whose last observed stamp is at or after this count (the part of a recording
  // not used to discover its goals); -inf: all.
  double score_from_s = -1e300;
  // Only these people are scored (their endpoints were not used to find the goals); empty: all.
  std::vector<std::uint64_t> scored_ids;
  // The served path model (intentd's: core/inference/prediction.h's defaults), run through
  // inference::InferenceStage as the pipeline runs it; its horizon and step are the protocol's.
  inference::PredictionParams served;
  // Other rollouts scored on the same windows (their horizon and step are the protocol's):
  // PathResult::candidates, in this order.
  std::vector<inference::PredictionParams> candidates;
};

struct PathErrors {
  std::size_t windows = 0;
  double ade_sum = 0.0, fde_sum = 0.0;
  double ade() const { return windows ? ade_sum / static_cast<double>(windows) : 0.0; }
  double fde() const { return windows ? fde_sum / static_cast<double>(windows) : 0.0; }
  void merge(const PathErrors& o) {
    windows += o.windows;
    ade_sum += o.ade_sum;
    fde_sum += o.fde_sum;
  }
};

struct PathResult {
  PathErrors constant_velocity;
  PathErrors served;                   // what GET /v1/agents serves (PathEvalParams::served)
  PathErrors most_likely_goal;         // the rollout served before: straight for the most likely goal, stopping on it
  PathErrors posterior_weighted;       // each goal's straight walk at the current speed, weighted by the posterior
  std::vector<PathErrors> candidates;  // PathEvalParams::candidates'
};

// samples sorted by (t, id). goals empty: only constant velocity is scored.
PathResult evaluatePaths(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                         const inference::InferenceParams& params, const PathEvalParams& eval = {});

}  // namespace intent::eval
