#include "eval/goal_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

namespace intent::eval {

namespace {

struct TrackIndex {
  std::vector<std::size_t> samples;  // indices into the sample list, in time order
};

std::map<std::uint64_t, TrackIndex> indexTracks(const std::vector<TrajectorySample>& samples) {
  std::map<std::uint64_t, TrackIndex> tracks;
  for (std::size_t i = 0; i < samples.size(); ++i) tracks[samples[i].id].samples.push_back(i);
  return tracks;
}

// Ranges [begin, end) of samples sharing a stamp.
std::vector<std::pair<std::size_t, std::size_t>> frames(const std::vector<TrajectorySample>& samples) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t b = 0; b < samples.size();) {
    std::size_t e = b;
    while (e < samples.size() && samples[e].t_s == samples[b].t_s) ++e;
    out.push_back({b, e});
    b = e;
  }
  return out;
}

void addScores(Scores& into, const Scores& from) {
  if (into.top1.empty()) {
    into.top1.assign(from.top1.size(), 0.0);
    into.p_true.assign(from.p_true.size(), 0.0);
  }
  const double a = static_cast<double>(into.trajectories), b = static_cast<double>(from.trajectories);
  if (a + b == 0.0) return;
  for (std::size_t i = 0; i < from.top1.size(); ++i) {
    into.top1[i] = (a * into.top1[i] + b * from.top1[i]) / (a + b);
    into.p_true[i] = (a * into.p_true[i] + b * from.p_true[i]) / (a + b);
  }
  into.trajectories += from.trajectories;
}

}  // namespace

std::vector<Method> standardMethods() {
  std::vector<Method> methods;
  methods.push_back({"counterfactual", {}});
  inference::InferenceParams cv;
  cv.model = inference::VelocityModel::kConstantVelocity;
  methods.push_back({"constant_velocity", cv});
  inference::InferenceParams plain;
  plain.goal_switch_rate_per_s = 0.0;
  plain.fit_velocity_noise = false;
  plain.fixed_velocity_sigma_mps = 0.5;
  methods.push_back({"plain_bayes", plain});
  return methods;
}

std::vector<std::uint64_t> allIds(const std::vector<TrajectorySample>& samples) {
  std::set<std::uint64_t> ids;
  for (const auto& s : samples) ids.insert(s.id);
  return {ids.begin(), ids.end()};
}

DiscoverySplit splitForDiscovery(const std::vector<TrajectorySample>& samples) {
  const auto tracks = indexTracks(samples);
  std::vector<double> starts;
  for (const auto& [id, track] : tracks) starts.push_back(samples[track.samples.front()].t_s);
  std::vector<double> sorted = starts;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted.empty() ? 0.0 : sorted[sorted.size() / 2];
  DiscoverySplit split;
  for (const auto& [id, track] : tracks) {
    if (samples[track.samples.front()].t_s < median) {
      split.endpoints.push_back(samples[track.samples.front()].position);
      split.endpoints.push_back(samples[track.samples.back()].position);
    } else {
      split.evaluate.push_back(id);
    }
  }
  return split;
}

SceneResult evaluateGoals(const std::vector<TrajectorySample>& samples,
                          const std::vector<inference::Goal>& goals,
                          const std::vector<std::uint64_t>& scored_ids,
                          const std::vector<Method>& methods, const GoalEvalParams& params) {
  const auto tracks = indexTracks(samples);
  const auto frame_ranges = frames(samples);
  SceneResult result;

  // Which trajectories count, their true goals and their checkpoints.
  struct Scored {
    std::size_t true_goal;
    std::vector<std::size_t> checkpoints;  // sample rank within the track, per fraction
    bool interacting = false;
  };
  std::unordered_map<std::uint64_t, Scored> scored;
  for (std::uint64_t id : scored_ids) {
    const auto it = tracks.find(id);
    if (it == tracks.end()) continue;
    const auto& idx = it->second.samples;
    if (idx.size() < params.min_samples) {
      ++result.skipped_short;
      continue;
    }
    const Vec2 end = samples[idx.back()].position;
    std::size_t best = 0;
    for (std::size_t g = 1; g < goals.size(); ++g)
      if (normSq(goals[g].position - end) < normSq(goals[best].position - end)) best = g;
    if (norm(goals[best].position - end) > params.max_goal_distance_m) {
      ++result.skipped_far_from_goal;
      continue;
    }
    Scored s{best, {}, false};
    for (double f : params.observed_fractions) {
      const auto seen = static_cast<std::size_t>(std::ceil(f * static_cast<double>(idx.size())));
      s.checkpoints.push_back(std::max<std::size_t>(seen, 1) - 1);
    }
    scored.emplace(id, std::move(s));
  }
  // Interaction: someone within the distance at the same stamp.
  for (const auto& [b, e] : frame_ranges)
    for (std::size_t i = b; i < e; ++i)
      for (std::size_t j = b; j < e; ++j)
        if (i != j && norm(samples[i].position - samples[j].position) < params.interaction_distance_m)
          if (auto it = scored.find(samples[i].id); it != scored.end()) it->second.interacting = true;
  result.trajectories = scored.size();
  for (const auto& [id, s] : scored) result.interacting += s.interacting ? 1 : 0;

  // Rank of each sample within its track, and its causal velocity.
  std::vector<std::size_t> rank(samples.size());
  std::vector<Vec2> velocity(samples.size());
  for (const auto& [id, track] : tracks) {
    for (std::size_t r = 0; r < track.samples.size(); ++r) {
      const std::size_t i = track.samples[r];
      rank[i] = r;
      if (r > 0) {
        const std::size_t p = track.samples[r - 1];
        velocity[i] = (samples[i].position - samples[p].position) / (samples[i].t_s - samples[p].t_s);
      }
    }
  }

  const std::size_t fractions = params.observed_fractions.size();
  for (const Method& method : methods) {
    inference::GoalInference inference(goals, method.params);
    // One scored trajectory's results per fraction; a checkpoint never reached (the person never
    // became an agent) keeps the uniform posterior and no top-1.
    struct TrackScores {
      std::vector<double> top1, p_true;
    };
    const double uniform = 1.0 / static_cast<double>(goals.size());
    std::unordered_map<std::uint64_t, TrackScores> per_track;
    for (const auto& [id, s] : scored)
      per_track[id] = {std::vector<double>(fractions, 0.0), std::vector<double>(fractions, uniform)};
    std::vector<inference::ObservedAgent> agents;
    for (const auto& [b, e] : frame_ranges) {
      agents.clear();
      for (std::size_t i = b; i < e; ++i)
        if (rank[i] > 0) agents.push_back({samples[i].id, samples[i].position, velocity[i]});
      if (!agents.empty()) inference.update(samples[b].t_s, agents);
      for (std::size_t i = b; i < e; ++i) {
        const auto it = scored.find(samples[i].id);
        if (it == scored.end()) continue;
        const inference::AgentBelief* belief = inference.belief(samples[i].id);
        if (belief == nullptr) continue;
        const std::size_t g_true = it->second.true_goal;
        for (std::size_t f = 0; f < fractions; ++f) {
          if (it->second.checkpoints[f] != rank[i]) continue;
          const double p = belief->posterior[g_true];
          bool top = true;  // strictly most likely
          for (std::size_t g = 0; g < goals.size(); ++g)
            if (g != g_true && belief->posterior[g] >= p) top = false;
          TrackScores& scores = per_track[samples[i].id];
          scores.top1[f] = top ? 1.0 : 0.0;
          scores.p_true[f] = p;
        }
      }
    }
    Scores all{0, std::vector<double>(fractions, 0.0), std::vector<double>(fractions, 0.0)};
    Scores inter = all;
    for (const auto& [id, s] : scored) {
      const TrackScores& scores = per_track[id];
      for (Scores* target : {&all, &inter}) {
        if (target == &inter && !s.interacting) continue;
        ++target->trajectories;
        for (std::size_t f = 0; f < fractions; ++f) {
          target->top1[f] += scores.top1[f];
          target->p_true[f] += scores.p_true[f];
        }
      }
    }
    for (Scores* target : {&all, &inter}) {
      if (target->trajectories == 0) continue;
      for (std::size_t f = 0; f < fractions; ++f) {
        target->top1[f] /= static_cast<double>(target->trajectories);
        target->p_true[f] /= static_cast<double>(target->trajectories);
      }
    }
    result.methods[method.name] = all;
    result.interacting_methods[method.name] = inter;
  }
  return result;
}

SceneResult pool(const std::vector<SceneResult>& scenes) {
  SceneResult total;
  for (const SceneResult& s : scenes) {
    total.trajectories += s.trajectories;
    total.skipped_far_from_goal += s.skipped_far_from_goal;
    total.skipped_short += s.skipped_short;
    total.interacting += s.interacting;
    for (const auto& [name, scores] : s.methods) addScores(total.methods[name], scores);
    for (const auto& [name, scores] : s.interacting_methods) addScores(total.interacting_methods[name], scores);
  }
  return total;
}

}  // namespace intent::eval
