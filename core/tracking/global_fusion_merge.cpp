// GlobalFusion's duplicate merge: two tracks one person has become (two cameras placing them
// beyond each other's gate) are merged once they have stayed close for merge_after_s.
//
// The pairs are looked at in the order of the all-pairs loop this replaces ((i, j), i < j), with
// the same effects, but only the pairs that loop could do anything with: those not ruled out by
// the cheap distance bound, those with a clock running, and every pair of a track a merge has
// moved. The others it only skipped. Same merges, same clocks, bit for bit.

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "tracking/global_fusion.h"

namespace intent::tracking {

namespace {

// The bound: the Mahalanobis distance is at least |d|^2 / trace of the summed covariances, so
// a pair twice beyond that is not close without inverting anything.
bool ruledOut(Vec2 a, Vec2 b, double trace_a, double trace_b, double gate_sq) {
  const double spread_trace = trace_a + trace_b;
  return spread_trace > 0.0 && normSq(b - a) > 2.0 * gate_sq * spread_trace;
}

// Every pair (i < j) the bound does not rule out, and maybe a few it does. Tracks of ordinary
// spread are swept in order of x, each against those within the bound's reach along x for the
// widest of them; the rest (wide, zero or not finite) are tried against everyone.
std::vector<std::pair<std::size_t, std::size_t>> unruledPairs(const std::vector<Vec2>& position,
                                                              const std::vector<double>& trace, double gate_sq) {
  const std::size_t n = position.size();
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (n < 2) return out;
  std::vector<double> sorted_trace(trace);
  std::nth_element(sorted_trace.begin(), sorted_trace.begin() + n / 2, sorted_trace.end());
  const double ordinary = 4.0 * sorted_trace[n / 2];  // NaN when the median is: then none is
  std::vector<std::size_t> swept, tried;
  for (std::size_t k = 0; k < n; ++k) {
    const bool plain = std::isfinite(position[k].x) && std::isfinite(position[k].y) && trace[k] > 0.0 &&
                       trace[k] <= ordinary;
    (plain ? swept : tried).push_back(k);
  }
  std::sort(swept.begin(), swept.end(), [&](std::size_t a, std::size_t b) {
    return position[a].x < position[b].x || (position[a].x == position[b].x && a < b);
  });
  // Two swept tracks farther apart along x than this are ruled out (a margin far above rounding).
  const double reach_sq = 2.0 * gate_sq * (2.0 * ordinary) * (1.0 + 1e-9);
  const auto add = [&](std::size_t a, std::size_t b) {
    if (!ruledOut(position[a], position[b], trace[a], trace[b], gate_sq)) out.push_back({std::min(a, b), std::max(a, b)});
  };
  for (std::size_t s = 0; s < swept.size(); ++s)
    for (std::size_t t = s + 1; t < swept.size(); ++t) {
      const double dx = position[swept[t]].x - position[swept[s]].x;
      if (dx * dx > reach_sq) break;
      add(swept[s], swept[t]);
    }
  std::vector<bool> is_tried(n, false);
  for (const std::size_t w : tried) {
    for (std::size_t k = 0; k < n; ++k)
      if (k != w && !(is_tried[k] && k < w)) add(w, k);  // a pair of two tried ones once
    is_tried[w] = true;
  }
  return out;
}

}  // namespace

void GlobalFusion::mergeDuplicates(double stamp_s) {
  if (!(params_.merge_after_s > 0)) return;
  const double gate_sq = params_.gate_sigma * params_.gate_sigma;
  const std::size_t n = tracks_.size();
  std::vector<bool> merged(n, false);
  std::vector<Vec2> position(n);
  std::vector<double> trace(n);
  // Whether the track may be in a pair with a clock running (only such a pair has an entry in
  // duplicate_since_ to erase).
  std::vector<bool> paired(n, false);
  const auto measure = [&](std::size_t k) {
    const Covariance2 p = tracks_[k].filter.positionCovariance();
    position[k] = tracks_[k].filter.position();
    trace[k] = p.xx + p.yy + tracks_[k].last_measurement_m2.xx + tracks_[k].last_measurement_m2.yy;
  };
  std::unordered_map<std::uint64_t, std::size_t> index_of;
  for (std::size_t k = 0; k < n; ++k) {
    measure(k);
    index_of[tracks_[k].id] = k;
  }
  auto pairs = unruledPairs(position, trace, gate_sq);
  for (const auto& [key, since] : duplicate_since_) {
    const auto a = index_of.find(key.first), b = index_of.find(key.second);
    if (a == index_of.end() || b == index_of.end() || a->second == b->second) continue;
    paired[a->second] = paired[b->second] = true;
    pairs.push_back({std::min(a->second, b->second), std::max(a->second, b->second)});
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  std::vector<bool> moved(n, false);  // kept in a merge: its position changed, its pairs all count
  std::vector<std::size_t> moved_list;
  const auto visit = [&](std::size_t i, std::size_t j) {
    GlobalTrack& a = tracks_[i];
    GlobalTrack& b = tracks_[j];
    // Tentative tracks too: one person whom two cameras place beyond each other's gate is two
    // candidates, each supported by one camera and each kept from confirmation by the other
    // camera, which sees the place (confirm_across_views). Cameras in step once got them
    // confirmed together by chance; merged, the person has the two cameras' support.
    if (merged[i] || merged[j]) return;
    const auto key = std::pair{std::min(a.id, b.id), std::max(a.id, b.id)};
    if (ruledOut(position[i], position[j], trace[i], trace[j], gate_sq)) {
      if (paired[i] && paired[j]) duplicate_since_.erase(key);
      return;
    }
    const Covariance2 spread = b.filter.positionCovariance() + a.last_measurement_m2 + b.last_measurement_m2;
    const bool close = a.filter.mahalanobisSq(b.filter.position(), spread) <= gate_sq;
    bool one_camera_sees_both = false;
    for (const int c : a.support)
      one_camera_sees_both = one_camera_sees_both || std::find(b.support.begin(), b.support.end(), c) != b.support.end();
    if (!close || one_camera_sees_both) {
      duplicate_since_.erase(key);
      return;
    }
    // Evidence only while cameras' latest beliefs have both; one that all missed leaves the clock.
    if (a.support.empty() || b.support.empty()) return;
    const auto since = duplicate_since_.try_emplace(key, stamp_s).first;
    paired[i] = paired[j] = true;
    if (stamp_s - since->second < params_.merge_after_s) return;
    const bool a_older = a.born_s <= b.born_s;
    GlobalTrack& keep = a_older ? a : b;
    const GlobalTrack& gone = a_older ? b : a;
    // The two estimates come from different cameras: fused as independent measurements.
    keep.filter.correct(gone.filter.position(), gone.filter.positionCovariance());
    for (const int c : gone.cameras)
      if (std::find(keep.cameras.begin(), keep.cameras.end(), c) == keep.cameras.end()) keep.cameras.push_back(c);
    for (const int c : gone.support)
      if (std::find(keep.support.begin(), keep.support.end(), c) == keep.support.end())
        keep.support.insert(std::upper_bound(keep.support.begin(), keep.support.end(), c), c);
    for (const auto& [c, hits] : gone.hits) keep.hits[c] = std::max(keep.hits[c], hits);
    merged[a_older ? j : i] = true;
    duplicate_since_.erase(since);
    const std::size_t kept = a_older ? i : j;
    measure(kept);  // the kept track moved: the bound no longer speaks for its pairs
    moved[kept] = true;
    moved_list.push_back(kept);
  };
  std::size_t next = 0;  // into pairs
  for (std::size_t i = 0; i < n; ++i) {
    // The pairs (i, j) in increasing j: the listed ones, every one once i has moved, and every
    // one with a track that has.
    std::size_t last = i;
    while (!merged[i]) {
      while (next < pairs.size() && pairs[next].first == i && pairs[next].second <= last) ++next;
      std::size_t j = n;
      if (moved[i]) {
        j = last + 1;
      } else {
        if (next < pairs.size() && pairs[next].first == i) j = pairs[next].second;
        for (const std::size_t m : moved_list)
          if (m > last && m < j) j = m;
      }
      if (j >= n) break;
      visit(i, j);
      last = j;
    }
    while (next < pairs.size() && pairs[next].first == i) ++next;
  }
  std::size_t index = 0;
  std::erase_if(tracks_, [&](const GlobalTrack&) { return merged[index++]; });
}

}  // namespace intent::tracking
