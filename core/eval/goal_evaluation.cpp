#include "eval/goal_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <unordered_map>

namespace intent::eval {

namespace {

using TrackIndex = std::map<std::uint64_t, std::vector<std::size_t>>;  // sample indices in time order

TrackIndex indexTracks(const std::vector<TrajectorySample>& samples) {
  TrackIndex tracks;
  for (std::size_t i = 0; i < samples.size(); ++i) tracks[samples[i].id].push_back(i);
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

struct Scored {
  std::size_t true_goal;
  std::vector<std::size_t> checkpoints;  // sample rank within the track, per fraction
  std::size_t first_interaction = std::numeric_limits<std::size_t>::max();  // rank
};

// Closest approach of two people keeping their velocities, within the horizon.
double closestApproach(Vec2 dp, Vec2 dv, double horizon_s) {
  const double vv = dot(dv, dv);
  const double t = vv > 0.0 ? std::clamp(-dot(dp, dv) / vv, 0.0, horizon_s) : 0.0;
  return norm(dp + dv * t);
}

}  // namespace

inference::InferenceParams paperParams() {
  inference::InferenceParams p;
  p.method = inference::CounterfactualMethod::kCopySimulation;
  p.goal_switch_rate_per_s = 0.0;
  p.fit_velocity_noise = false;
  p.fixed_velocity_sigma_mps = 0.5;
  p.reset_on_reaching_goal = false;
  return p;
}

std::vector<Method> standardMethods(const inference::InferenceParams& product) {
  std::vector<Method> methods;
  methods.push_back({"counterfactual", product});
  inference::InferenceParams cv = product;
  cv.model = inference::VelocityModel::kConstantVelocity;
  methods.push_back({"constant_velocity", cv});
  inference::InferenceParams plain;
  plain.goal_switch_rate_per_s = 0.0;
  plain.fit_velocity_noise = false;
  plain.fixed_velocity_sigma_mps = 0.5;
  methods.push_back({"plain_bayes", plain});
  methods.push_back({"paper", paperParams()});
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
  for (const auto& [id, track] : tracks) starts.push_back(samples[track.front()].t_s);
  std::sort(starts.begin(), starts.end());
  const double median = starts.empty() ? 0.0 : starts[starts.size() / 2];
  DiscoverySplit split;
  for (const auto& [id, track] : tracks) {
    if (samples[track.front()].t_s < median) {
      split.endpoints.push_back(samples[track.front()].position);
      split.endpoints.push_back(samples[track.back()].position);
    } else {
      split.evaluate.push_back(id);
    }
  }
  return split;
}

namespace {

// What every method is scored on: the trajectories that count and each sample's place.
struct Prepared {
  TrackIndex tracks;
  std::vector<std::pair<std::size_t, std::size_t>> frame_ranges;
  std::unordered_map<std::uint64_t, Scored> scored;
  std::vector<std::size_t> rank;  // of each sample within its track
  std::vector<Vec2> velocity;     // each sample's causal velocity (zero at rank 0)
};

// Which trajectories count, their true goals and their checkpoints; the skipped ones counted.
void selectScored(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                  const std::vector<std::uint64_t>& scored_ids, const GoalEvalParams& params, Prepared& p,
                  SceneResult& result) {
  for (std::uint64_t id : scored_ids) {
    const auto it = p.tracks.find(id);
    if (it == p.tracks.end()) continue;
    const auto& idx = it->second;
    if (idx.size() < params.min_samples) {
      ++result.skipped_short;
      continue;
    }
    const std::size_t best = inference::nearestGoal(goals, samples[idx.back()].position, params.max_goal_distance_m);
    if (best == goals.size()) {
      ++result.skipped_far_from_goal;
      continue;
    }
    Scored s{best, {}};
    for (double f : params.observed_fractions) {
      const auto seen = static_cast<std::size_t>(std::ceil(f * static_cast<double>(idx.size())));
      s.checkpoints.push_back(std::max<std::size_t>(seen, 1) - 1);
    }
    p.scored.emplace(id, std::move(s));
  }
}

// Rank of each sample within its track, and its causal velocity.
void rankSamples(const std::vector<TrajectorySample>& samples, Prepared& p) {
  p.rank.assign(samples.size(), 0);
  p.velocity.assign(samples.size(), Vec2{0.0, 0.0});
  for (const auto& [id, track] : p.tracks) {
    for (std::size_t r = 0; r < track.size(); ++r) {
      const std::size_t i = track[r];
      p.rank[i] = r;
      if (r > 0) {
        const std::size_t prev = track[r - 1];
        p.velocity[i] = (samples[i].position - samples[prev].position) / (samples[i].t_s - samples[prev].t_s);
      }
    }
  }
}

// Interaction: the first rank at which someone's constant-velocity closest approach comes
// near (both need a velocity, i.e. a second sample).
void markInteractions(const std::vector<TrajectorySample>& samples, const GoalEvalParams& params, Prepared& p) {
  for (const auto& [b, e] : p.frame_ranges)
    for (std::size_t i = b; i < e; ++i) {
      const auto it = p.scored.find(samples[i].id);
      if (it == p.scored.end() || p.rank[i] == 0 || it->second.first_interaction <= p.rank[i]) continue;
      for (std::size_t j = b; j < e; ++j) {
        if (j == i || p.rank[j] == 0) continue;
        if (closestApproach(samples[j].position - samples[i].position, p.velocity[j] - p.velocity[i],
                            params.interaction_horizon_s) < params.interaction_distance_m) {
          it->second.first_interaction = p.rank[i];
          break;
        }
      }
    }
}

// One method replayed over the recording: each scored trajectory's posterior at its checkpoints.
// A checkpoint never reached (the person never became an agent) keeps the uniform posterior.
std::unordered_map<std::uint64_t, std::vector<std::vector<double>>> posteriorsAtCheckpoints(
    const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals, const Method& method,
    std::size_t fractions, const Prepared& p) {
  const std::vector<double> uniform(goals.size(), 1.0 / static_cast<double>(goals.size()));
  inference::GoalInference inference(goals, method.params);
  std::unordered_map<std::uint64_t, std::vector<std::vector<double>>> at_checkpoint;
  for (const auto& [id, s] : p.scored) at_checkpoint[id].assign(fractions, uniform);
  std::vector<inference::ObservedAgent> agents;
  for (const auto& [b, e] : p.frame_ranges) {
    agents.clear();
    for (std::size_t i = b; i < e; ++i)
      if (p.rank[i] > 0) agents.push_back({samples[i].id, samples[i].position, p.velocity[i]});
    if (!agents.empty()) inference.update(samples[b].t_s, agents);
    for (std::size_t i = b; i < e; ++i) {
      const auto it = p.scored.find(samples[i].id);
      if (it == p.scored.end()) continue;
      const inference::AgentBelief* belief = inference.belief(samples[i].id);
      if (belief == nullptr) continue;
      for (std::size_t f = 0; f < fractions; ++f)
        if (it->second.checkpoints[f] == p.rank[i]) at_checkpoint[samples[i].id][f] = belief->posterior;
    }
  }
  return at_checkpoint;
}

// A method's scores (all and interacting) and, when asked, its posteriors, into result.
void scoreMethod(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                 const Method& method, const GoalEvalParams& params, const Prepared& p, SceneResult& result) {
  const std::size_t fractions = params.observed_fractions.size();
  auto at_checkpoint = posteriorsAtCheckpoints(samples, goals, method, fractions, p);
  Scores all, inter;
  all.at.resize(fractions);
  inter.at.resize(fractions);
  for (const auto& [id, s] : p.scored)
    for (std::size_t f = 0; f < fractions; ++f) {
      all.at[f].add(at_checkpoint[id][f], s.true_goal);
      if (s.first_interaction <= s.checkpoints[f]) inter.at[f].add(at_checkpoint[id][f], s.true_goal);
    }
  result.methods[method.name] = all;
  result.interacting_methods[method.name] = inter;
  if (!params.keep_posteriors) return;
  auto& kept = result.posteriors[method.name];
  for (const auto& [id, s] : p.scored) {
    TrajectoryPosteriors t{id, s.true_goal, {}, at_checkpoint[id]};
    for (std::size_t f = 0; f < fractions; ++f) t.interacting.push_back(s.first_interaction <= s.checkpoints[f]);
    kept.push_back(std::move(t));
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
}

}  // namespace

SceneResult evaluateGoals(const std::vector<TrajectorySample>& samples, const std::vector<inference::Goal>& goals,
                          const std::vector<std::uint64_t>& scored_ids, const std::vector<Method>& methods,
                          const GoalEvalParams& params) {
  Prepared p;
  p.tracks = indexTracks(samples);
  p.frame_ranges = frames(samples);
  const std::size_t fractions = params.observed_fractions.size();
  SceneResult result;
  result.interacting.assign(fractions, 0);
  selectScored(samples, goals, scored_ids, params, p, result);
  result.trajectories = p.scored.size();
  rankSamples(samples, p);
  markInteractions(samples, params, p);
  for (const auto& [id, s] : p.scored)
    for (std::size_t f = 0; f < fractions; ++f)
      if (s.first_interaction <= s.checkpoints[f]) ++result.interacting[f];
  for (const Method& method : methods) scoreMethod(samples, goals, method, params, p, result);
  return result;
}

SceneResult pool(const std::vector<SceneResult>& scenes) {
  SceneResult total;
  for (const SceneResult& s : scenes) {
    total.trajectories += s.trajectories;
    total.skipped_far_from_goal += s.skipped_far_from_goal;
    total.skipped_short += s.skipped_short;
    if (total.interacting.size() < s.interacting.size()) total.interacting.resize(s.interacting.size());
    for (std::size_t f = 0; f < s.interacting.size(); ++f) total.interacting[f] += s.interacting[f];
    for (const auto& [name, scores] : s.methods) total.methods[name].merge(scores);
    for (const auto& [name, scores] : s.interacting_methods) total.interacting_methods[name].merge(scores);
  }
  return total;
}

}  // namespace intent::eval
