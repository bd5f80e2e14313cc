#include "eval/path_evaluation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "inference/inference_stage.h"
#include "inference/prediction.h"

namespace intent::eval {

namespace {

// Samples grouped by stamp, in time order; the stamp of each group.
struct Frames {
  std::vector<double> stamps;
  std::vector<std::unordered_map<std::uint64_t, Vec2>> at;
};

Frames framesOf(const std::vector<TrajectorySample>& samples) {
  Frames f;
  for (const auto& s : samples) {
    if (f.stamps.empty() || s.t_s != f.stamps.back()) {
      f.stamps.push_back(s.t_s);
      f.at.emplace_back();
    }
    f.at.back()[s.id] = s.position;
  }
  return f;
}

bool consecutive(const Frames& f, std::size_t first, std::size_t count, double step) {
  if (first + count > f.stamps.size()) return false;
  for (std::size_t k = first + 1; k < first + count; ++k)
    if (std::abs(f.stamps[k] - f.stamps[k - 1] - step) > 1e-6 * step) return false;
  return true;
}

// Each person's frames (indices into Frames::at), in time order.
using Tracks = std::unordered_map<std::uint64_t, std::vector<std::size_t>>;

Tracks tracksOf(const Frames& f) {
  Tracks tracks;
  for (std::size_t t = 0; t < f.at.size(); ++t)
    for (const auto& [id, p] : f.at[t]) tracks[id].push_back(t);
  return tracks;
}

// One scored window: the last observed position, the one before it, and the future samples.
struct Window {
  Vec2 now, before;
  std::vector<Vec2> truth;
};

// The window of `id` whose last observed sample is frame t (the person's sample `index`), if
// the rule scores one.
std::optional<Window> windowAt(const Frames& f, const std::vector<std::size_t>& track, std::size_t index,
                               std::uint64_t id, const PathEvalParams& eval) {
  const std::size_t t = track[index];
  Window w;
  w.now = f.at[t].at(id);
  if (eval.windows == WindowRule::kPartial) {
    const std::size_t after = track.size() - 1 - index;
    if (index + 1 < eval.observed || after < eval.min_predicted) return std::nullopt;
    w.before = f.at[track[index - 1]].at(id);
    for (std::size_t k = 1; k <= std::min(after, eval.predicted); ++k) w.truth.push_back(f.at[track[index + k]].at(id));
    return w;
  }
  if (t + 1 < eval.observed) return std::nullopt;
  const std::size_t first = t + 1 - eval.observed;
  if (!consecutive(f, first, eval.observed + eval.predicted, eval.step_s)) return std::nullopt;
  for (std::size_t k = first; k < first + eval.observed + eval.predicted; ++k)
    if (f.at[k].count(id) == 0) return std::nullopt;
  w.before = f.at[t - 1].at(id);
  for (std::size_t k = 1; k <= eval.predicted; ++k) w.truth.push_back(f.at[t + k].at(id));
  return w;
}

// predicted holds at least as many steps as truth; the error over the steps truth holds.
void score(PathErrors& into, const std::vector<Vec2>& predicted, const std::vector<Vec2>& truth) {
  double sum = 0.0;
  for (std::size_t k = 0; k < truth.size(); ++k) sum += norm(predicted[k] - truth[k]);
  ++into.windows;
  into.ade_sum += sum / static_cast<double>(truth.size());
  into.fde_sum += norm(predicted[truth.size() - 1] - truth.back());
}

// Each goal's straight walk at the current speed (stopping at the goal), weighted by its
// probability.
std::vector<Vec2> posteriorWeighted(const std::vector<inference::Goal>& goals, const std::vector<double>& posterior,
                                    Vec2 now, double speed, const PathEvalParams& eval) {
  std::vector<Vec2> weighted(eval.predicted, Vec2{0.0, 0.0});
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Vec2 to_goal = goals[g].position - now;
    const double distance = norm(to_goal);
    for (std::size_t k = 1; k <= eval.predicted; ++k) {
      const double travelled = std::min(distance, speed * eval.step_s * static_cast<double>(k));
      const Vec2 at = distance > 0.0 ? now + to_goal * (travelled / distance) : now;
      weighted[k - 1] += at * posterior[g];
    }
  }
  return weighted;
}

}  // namespace

namespace {

// The product's frame: everyone with a sample one step back (a velocity), in id order.
void agentsAt(const Frames& f, std::size_t t, std::vector<inference::ObservedAgent>& agents) {
  agents.clear();
  if (t == 0) return;
  for (const auto& [id, p] : f.at[t])
    if (const auto prev = f.at[t - 1].find(id); prev != f.at[t - 1].end())
      agents.push_back({id, p, (p - prev->second) / (f.stamps[t] - f.stamps[t - 1])});
  std::sort(agents.begin(), agents.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
}

// This frame's predictions: the served paths (the stage's), the old rollout and the candidates,
// each by agent id.
struct FramePaths {
  std::unordered_map<std::uint64_t, std::size_t> index;  // into the stage's paths
  std::vector<inference::PredictedPath> most_likely;
  std::vector<std::vector<inference::PredictedPath>> candidates;
};

// Windows whose last observed sample is frame t, scored for every method.
void scoreFrame(const Frames& f, const Tracks& tracks, std::size_t t, const std::unordered_set<std::uint64_t>& scored,
                const PathEvalParams& eval, const inference::InferenceStage* stage, const FramePaths& paths,
                PathResult& result) {
  for (const auto& entry : f.at[t]) {
    const std::uint64_t id = entry.first;
    if (!scored.empty() && scored.count(id) == 0) continue;
    const std::vector<std::size_t>& track = tracks.at(id);
    const auto index = static_cast<std::size_t>(std::lower_bound(track.begin(), track.end(), t) - track.begin());
    const std::optional<Window> w = windowAt(f, track, index, id, eval);
    if (!w) continue;
    const Vec2 step = w->now - w->before;
    std::vector<Vec2> cv;
    for (std::size_t k = 1; k <= w->truth.size(); ++k) cv.push_back(w->now + step * static_cast<double>(k));
    score(result.constant_velocity, cv, w->truth);
    if (stage == nullptr) continue;
    const auto it = paths.index.find(id);
    const inference::AgentBelief* b = stage->inference().belief(id);
    if (it == paths.index.end() || b == nullptr) continue;
    score(result.served, stage->paths()[it->second].positions, w->truth);
    score(result.most_likely_goal, paths.most_likely[it->second].positions, w->truth);
    for (std::size_t c = 0; c < paths.candidates.size(); ++c)
      score(result.candidates[c], paths.candidates[c][it->second].positions, w->truth);
    const std::vector<inference::Goal> goals(stage->inference().goals().begin(), stage->inference().goals().end());
    score(result.posterior_weighted, posteriorWeighted(goals, b->posterior, w->now, norm(step) / eval.step_s, eval),
          w->truth);
  }
}

}  // namespace

PathResult evaluatePaths(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                         const inference::InferenceParams& params, const PathEvalParams& eval) {
  if (eval.observed < 2 || eval.predicted == 0 || eval.min_predicted == 0 || eval.min_predicted > eval.predicted)
    throw std::invalid_argument("evaluatePaths: need observed >= 2 and 1 <= min_predicted <= predicted");
  const Frames f = framesOf(samples);
  const Tracks tracks = tracksOf(f);
  PathResult result;
  // The served model at the protocol's horizon and spacing, and the rollouts it is compared with.
  const auto protocol = [&](inference::PredictionParams p) {
    p.horizon_s = eval.step_s * static_cast<double>(eval.predicted);
    p.step_s = eval.step_s;
    return p;
  };
  inference::PredictionParams old_rollout = protocol({});
  old_rollout.model = inference::PathModel::kMostLikelyGoal;
  std::vector<inference::PredictionParams> candidates;
  for (const auto& c : eval.candidates) candidates.push_back(protocol(c));
  result.candidates.resize(candidates.size());
  std::optional<inference::InferenceStage> stage;
  if (!goals.empty()) stage.emplace(goals, params, protocol(eval.served));
  const std::unordered_set<std::uint64_t> scored(eval.scored_ids.begin(), eval.scored_ids.end());
  std::vector<inference::ObservedAgent> agents;
  SerialFor serial;
  FramePaths paths;
  for (std::size_t t = 0; t < f.stamps.size(); ++t) {
    // The product sees this frame: intentd's inference tick (InferenceStage), then the others.
    paths = {};
    agentsAt(f, t, agents);
    if (stage && !agents.empty()) {
      if (!stage->infer(f.stamps[t], agents, serial) || !stage->predict(serial))
        throw std::invalid_argument("evaluatePaths: the inference stage refused frame " + std::to_string(t));
      for (std::size_t i = 0; i < stage->paths().size(); ++i) paths.index[stage->paths()[i].id] = i;
      paths.most_likely = inference::predictPaths(stage->inference(), old_rollout);
      for (const auto& c : candidates) paths.candidates.push_back(inference::predictPaths(stage->inference(), c));
    }
    if (f.stamps[t] < eval.score_from_s) continue;
    scoreFrame(f, tracks, t, scored, eval, stage ? &*stage : nullptr, paths, result);
  }
  return result;
}

}  // namespace intent::eval
