#include "tracking/global_fusion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/polygon.h"
#include "metrics/hungarian.h"
#include "tracking/neighbourhood.h"

namespace intent::tracking {

GlobalFusion::GlobalFusion(const GlobalFusionParams& params) : params_(params) {
  const auto probability = [](double p) { return p > 0.0 && p < 1.0; };
  if (!(params_.freshness_s >= 0) || !(params_.gate_sigma > 0) || !(params_.acceleration_noise_mps2 >= 0) ||
      !(params_.initial_speed_std_mps > 0) || params_.hits_to_confirm < 1 || !(params_.max_coast_s >= 0) ||
      !(params_.measurement_dof >= 0) || !(params_.merge_after_s >= 0) || !(params_.belief_speed_std_mps >= 0) ||
      !(params_.miss_halving_s > 0) || !(params_.occlusion_distance_m >= 0) || !(params_.max_occluded_s >= 0) ||
      !(params_.appearance_std > 0) ||
      !(params_.appearance_learning_rate >= 0 && params_.appearance_learning_rate <= 1) ||
      !probability(params_.existence_on_update) || !probability(params_.report_existence))
    throw std::invalid_argument(
        "GlobalFusionParams: gate and speed std must be > 0, times, noise and dof >= 0, "
        "hits_to_confirm >= 1, miss_halving_s > 0, probabilities strictly between 0 and 1");
}

void GlobalFusion::receive(const Belief& belief) {
  if (belief.version != kBeliefVersion)
    throw std::invalid_argument("GlobalFusion: belief version " + std::to_string(belief.version) +
                                ", this build understands " + std::to_string(kBeliefVersion));
  if (!std::isfinite(belief.stamp_s)) throw std::invalid_argument("GlobalFusion: belief stamp is not finite");
  latest_[belief.camera] = belief;
}

void GlobalFusion::receive(int camera, double stamp_s, std::span<const BeliefComponent> components) {
  receive(Belief{kBeliefVersion, camera, stamp_s, {components.begin(), components.end()}});
}

void GlobalFusion::setFieldOfView(int camera, std::vector<Vec2> ground_polygon) {
  field_of_view_[camera] = std::move(ground_polygon);
}

double GlobalFusion::watchedSeconds(Vec2 where) const {
  double seconds = 0.0;
  for (std::size_t k = 0; k < fused_cameras_.size(); ++k) {
    const auto fov = field_of_view_.find(fused_cameras_[k]);
    if (fov == field_of_view_.end() || insidePolygon(fov->second, where)) seconds += fused_watched_s_[k];
  }
  return seconds;
}

bool GlobalFusion::confirmable(const GlobalTrack& t) const {
  int hits = 0;
  for (const auto& [camera, n] : t.hits) hits = std::max(hits, n);
  if (hits < params_.hits_to_confirm) return false;
  if (!params_.confirm_across_views || t.support.size() >= 2) return true;
  // Supported by one camera: fine if no other live camera could have seen it.
  for (const int camera : last_cameras_) {
    if (std::find(t.support.begin(), t.support.end(), camera) != t.support.end()) continue;
    const auto fov = field_of_view_.find(camera);
    if (fov == field_of_view_.end() || !insidePolygon(fov->second, t.filter.position())) continue;
    return false;
  }
  return true;
}

void GlobalFusion::updateSupport() {
  const auto has = [](const std::vector<int>& v, int c) { return std::find(v.begin(), v.end(), c) != v.end(); };
  for (GlobalTrack& t : tracks_) {
    for (const int c : fused_cameras_) {
      const bool updated = has(t.cameras, c), supports = has(t.support, c);
      if (updated && !supports) t.support.insert(std::upper_bound(t.support.begin(), t.support.end(), c), c);
      if (!updated && supports) std::erase(t.support, c);
    }
    std::erase_if(t.support, [&](int c) { return !has(last_cameras_, c); });
  }
}

void GlobalFusion::correct(GlobalTrack& t, const GaussianComponent& g) const {
  Covariance2 r = g.covariance;
  if (params_.measurement_dof > 0) {
    // One step of the variational Student-t update: the measurement's covariance scaled by the
    // expected inverse of its precision weight given how far off it is.
    const double d2 = t.filter.mahalanobisSq(g.mean, r);
    const double widen = (params_.measurement_dof + d2) / (params_.measurement_dof + 2.0);
    if (widen > 1.0) r = {r.xx * widen, r.xy * widen, r.yy * widen};
  }
  t.filter.correct(g.mean, r);
  t.last_measurement_m2 = g.covariance;
}

void GlobalFusion::associate(int camera, std::span<const BeliefComponent> components, double stamp_s,
                             std::vector<Unexplained>& unexplained) {
  const std::size_t nt = tracks_.size(), nc = components.size();
  const double inv_app = 1.0 / params_.appearance_std;
  const double gate = std::sqrt(params_.gate_sigma * params_.gate_sigma + inv_app * inv_app);
  std::vector<Vec2> track_position(nt);
  std::vector<double> track_trace(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    const Covariance2 p = tracks_[i].filter.positionCovariance();
    track_position[i] = tracks_[i].filter.position();
    track_trace[i] = p.xx + p.yy;
  }
  std::vector<metrics::GatedPair> pairs, chosen_from;
  gatedPairs(components, track_position, track_trace, gate, pairs);
  // Confirmed tracks choose first, so a candidate born a moment ago cannot take the component
  // of a person it happens to stand next to. A pair is matched only where that costs less than
  // leaving both the track and the component unexplained (the gate, the cost of a pair at its
  // edge), not wherever it makes one match more: in a crowd, a track whose person this camera
  // missed would otherwise take a neighbour's component at the gate's edge and push that
  // neighbour's track onto the next person's, and the identities slide along the chain.
  std::vector<bool> taken(nc, false);
  std::vector<std::size_t> updated;  // rows, confirmed ones first, each in increasing order
  std::vector<std::size_t> component_of(nt);
  for (const bool confirmed : {true, false}) {
    chosen_from.clear();
    for (const metrics::GatedPair& p : pairs)
      if (tracks_[p.row].confirmed == confirmed && !taken[p.col]) chosen_from.push_back(p);
    const auto assign = metrics::sparseGatedAssignment(chosen_from, nt, nc, gate, /*most_pairs_first=*/false);
    for (std::size_t i = 0; i < nt; ++i) {
      if (assign[i] < 0) continue;
      component_of[i] = static_cast<std::size_t>(assign[i]);
      taken[component_of[i]] = true;
      updated.push_back(i);
    }
  }
  // Nobody else close by (before this camera moved anyone): this track's observation is its
  // own, and may teach it its colours.
  const std::vector<bool> alone = aloneAmong(track_position, updated, params_.occlusion_distance_m);
  for (std::size_t u = 0; u < updated.size(); ++u) {
    GlobalTrack& t = tracks_[updated[u]];
    const BeliefComponent& c = components[component_of[updated[u]]];
    correct(t, c.gaussian);
    if (alone[u]) blendAppearance(t.appearance, c.appearance, params_.appearance_learning_rate);
    t.cameras.push_back(camera);
    ++t.hits[camera];
    t.last_seen_s = stamp_s;
  }
  // What is left may be somebody new, even next to a track this camera just updated: the
  // camera told them apart. (Pieces of one person's cloud are merged by the camera itself,
  // LocalTrackerParams::one_component_per_detection; another view's ghost is not confirmed
  // unless two cameras see it at once.)
  for (std::size_t j = 0; j < nc; ++j)
    if (!taken[j]) unexplained.push_back({camera, components[j]});
}

void GlobalFusion::birth(std::span<const Unexplained> unexplained, double stamp_s) {
  // Greedy, in camera order: each component joins the first new group within the gate that has
  // nothing from its camera yet, else starts one. A group is the information-weighted fusion of
  // its members.
  struct Group {
    CvKalman filter;
    std::vector<int> cameras;
    Vec2 velocity_sum;
    Appearance appearance;
  };
  std::vector<Group> groups;
  const double gate_sq = params_.gate_sigma * params_.gate_sigma;
  for (const Unexplained& u : unexplained) {
    const GaussianComponent& g = u.component.gaussian;
    Group* best = nullptr;
    double best_d2 = gate_sq;
    for (Group& group : groups) {
      if (std::find(group.cameras.begin(), group.cameras.end(), u.camera) != group.cameras.end()) continue;
      const double d2 = group.filter.mahalanobisSq(g.mean, g.covariance);
      if (d2 <= best_d2) best_d2 = d2, best = &group;
    }
    if (best) {
      best->filter.correct(g.mean, g.covariance);
      if (best->appearance.empty()) best->appearance = u.component.appearance;
      best->cameras.push_back(u.camera);
      best->velocity_sum += u.component.velocity_mps;
    } else {
      groups.push_back({CvKalman::start(g.mean, g.covariance, {}, params_.initial_speed_std_mps),
                        {u.camera},
                        u.component.velocity_mps,
                        u.component.appearance});
    }
  }
  for (Group& group : groups) {
    // The cameras' own velocity estimates start the track's.
    const Vec2 v = group.velocity_sum * (1.0 / static_cast<double>(group.cameras.size()));
    group.filter.x[2] = v.x, group.filter.x[3] = v.y;
    std::map<int, int> hits;
    for (const int c : group.cameras) hits[c] = 1;
    std::vector<int> support = group.cameras;
    std::sort(support.begin(), support.end());
    tracks_.push_back({next_id_++, group.filter, std::move(hits), stamp_s, stamp_s, std::move(group.cameras),
                       std::move(support), false, 0.0, false, std::move(group.appearance)});
  }
}

std::span<const BeliefComponent> GlobalFusion::shiftedTo(const Belief& belief, double stamp_s) {
  const double age = stamp_s - belief.stamp_s;
  if (!(age > 0.0)) return belief.components;
  shifted_.assign(belief.components.begin(), belief.components.end());
  const double widen = (params_.belief_speed_std_mps * age) * (params_.belief_speed_std_mps * age);
  for (BeliefComponent& c : shifted_) {
    c.gaussian.mean += c.velocity_mps * age;
    c.gaussian.covariance.xx += widen;
    c.gaussian.covariance.yy += widen;
  }
  return shifted_;
}

void GlobalFusion::judge(GlobalTrack& t, double stamp_s, std::vector<Track>& out) {
  const bool seen_now = t.last_seen_s == stamp_s;
  // Nothing new about this place (no camera fused now watches it): its state stands.
  const double watched_now = seen_now ? 0.0 : watchedSeconds(t.filter.position());
  const bool news = seen_now || watched_now > 0.0;
  // Hidden behind the nearest person seen now, if any is that close (an occlusion group).
  const GlobalTrack* occluder = nullptr;
  double nearest_m = params_.occlusion_distance_m;
  // Only a track whose colours are known can be given its identity back when the group
  // splits; without images, a missed track next to another is as likely a duplicate of it.
  if (news && !seen_now && !t.appearance.empty())
    for (const GlobalTrack& other : tracks_)
      if (const double d = norm(other.filter.position() - t.filter.position());
          other.last_seen_s == stamp_s && d < nearest_m)
        nearest_m = d, occluder = &other;
  if (news) t.occluded = occluder != nullptr;
  // A hidden person stays with the group, not on their own last heading: the occluder's
  // position is a pseudo-measurement as uncertain as the group is wide.
  if (occluder) {
    const double r = params_.occlusion_distance_m * params_.occlusion_distance_m;
    t.filter.correct(occluder->filter.position(), {r, 0.0, r});
  }
  if (seen_now) {
    t.existence = params_.existence_on_update;
    if (!t.confirmed) t.confirmed = confirmable(t);
  } else if (const double watched = t.occluded ? 0.0 : watched_now; watched > 0.0) {
    const double odds = t.existence / (1.0 - t.existence) * std::exp2(-watched / params_.miss_halving_s);
    t.existence = odds / (1.0 + odds);
  }
  // A hidden person is kept, not reported: next to someone seen, a duplicate of that person
  // (a view's calibration error) looks just the same, and reporting both would count twice.
  if (t.confirmed && !t.occluded && t.existence >= params_.report_existence)
    out.push_back({kTrackVersion, t.id, t.filter.position(), t.filter.velocity(), t.filter.positionCovariance(),
                   stamp_s - t.born_s, t.support, t.existence});
}

std::vector<Track> GlobalFusion::update(double stamp_s) {
  if (!std::isfinite(stamp_s) || (started_ && !(stamp_s > last_stamp_)))
    throw std::invalid_argument("GlobalFusion::update: stamp " + std::to_string(stamp_s) + " does not advance");
  const double dt = started_ ? stamp_s - last_stamp_ : 0.0;
  last_stamp_ = stamp_s;
  started_ = true;
  for (GlobalTrack& t : tracks_) {
    t.filter.predict(dt, params_.acceleration_noise_mps2);
    t.cameras.clear();
  }
  last_cameras_.clear();
  fused_cameras_.clear();
  fused_watched_s_.clear();
  std::vector<Unexplained> unexplained;
  for (const auto& [camera, belief] : latest_) {
    if (stamp_s - belief.stamp_s > params_.freshness_s || belief.stamp_s > stamp_s) continue;
    last_cameras_.push_back(camera);
    // A measurement counts once: a belief already fused (fusion running faster than this
    // camera) leaves the tracks coasting on their prediction.
    auto [fused, first_time] = fused_stamp_.try_emplace(camera, belief.stamp_s);
    if (!first_time && belief.stamp_s <= fused->second) continue;
    // The time this belief covers: since the camera's previous one, whatever updates ran
    // between (fusion ticks at irregular times, for each camera's data as it arrives). A camera
    // back from silence covers no more than a fresh belief can be old.
    const double since = first_time ? dt : belief.stamp_s - fused->second;
    fused_watched_s_.push_back(std::min(since, std::max(params_.freshness_s, dt)));
    fused->second = belief.stamp_s;
    fused_cameras_.push_back(camera);
    associate(camera, shiftedTo(belief, stamp_s), stamp_s, unexplained);
  }
  updateSupport();
  mergeDuplicates(stamp_s);
  std::vector<Track> out;
  for (GlobalTrack& t : tracks_) judge(t, stamp_s, out);
  birth(unexplained, stamp_s);
  std::erase_if(tracks_, [&](const GlobalTrack& t) {
    return stamp_s - t.last_seen_s > (t.occluded ? params_.max_occluded_s : params_.max_coast_s);
  });
  // A pair whose track is gone is no longer a pair.
  std::erase_if(duplicate_since_, [&](const auto& entry) {
    const auto alive = [&](std::uint64_t id) {
      return std::any_of(tracks_.begin(), tracks_.end(), [&](const GlobalTrack& t) { return t.id == id; });
    };
    return !alive(entry.first.first) || !alive(entry.first.second);
  });
  return out;
}

}  // namespace intent::tracking
