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
    const bool plain =
        std::isfinite(position[k].x) && std::isfinite(position[k].y) && trace[k] > 0.0 && trace[k] <= ordinary;
    (plain ? swept : tried).push_back(k);
  }
  std::sort(swept.begin(), swept.end(), [&](std::size_t a, std::size_t b) {
    return position[a].x < position[b].x || (position[a].x == position[b].x && a < b);
  });
  // Two swept tracks farther apart along x than this are ruled out (a margin far above rounding).
  const double reach_sq = 2.0 * gate_sq * (2.0 * ordinary) * (1.0 + 1e-9);
  const auto add = [&](std::size_t a, std::size_t b) {
    if (!ruledOut(position[a], position[b], trace[a], trace[b], gate_sq))
      out.push_back({std::min(a, b), std::max(a, b)});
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

// One call of mergeDuplicates: the tracks' positions and spreads, the pairs to look at, and
// what the merges so far have done.
class GlobalFusion::MergePass {
 public:
  MergePass(GlobalFusion& fusion, double stamp_s);
  // The pairs (i, j), i < j, in the all-pairs loop's order: the listed ones, every one once i has
  // moved, and every one with a track that has. Merges tracks as it goes.
  void run();
  // Whether a merge has fused track k into another (it is erased after the pass).
  bool merged(std::size_t k) const { return merged_[k]; }

 private:
  void measure(std::size_t k);
  // The unruled pairs and those with a clock running, sorted, each once.
  void listPairs();
  // The next j > last to visit with i (n when there is none).
  std::size_t nextPartner(std::size_t i, std::size_t last);
  // The all-pairs loop's body for (i, j): the pair's clock, and the merge when it has run out.
  void visit(std::size_t i, std::size_t j);
  // i and j, that have been one person for merge_after_s, become the older of the two.
  void merge(std::size_t i, std::size_t j);

  GlobalFusion& fusion_;
  std::vector<GlobalTrack>& tracks_;
  const double stamp_s_;
  const double gate_sq_;
  const std::size_t n_;
  std::vector<bool> merged_;
  std::vector<Vec2> position_;
  std::vector<double> trace_;
  // Whether the track may be in a pair with a clock running (only such a pair has an entry in
  // duplicate_since_ to erase).
  std::vector<bool> paired_;
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;
  std::size_t next_ = 0;     // into pairs_
  std::vector<bool> moved_;  // kept in a merge: its position changed, its pairs all count
  std::vector<std::size_t> moved_list_;
};

GlobalFusion::MergePass::MergePass(GlobalFusion& fusion, double stamp_s)
    : fusion_(fusion),
      tracks_(fusion.tracks_),
      stamp_s_(stamp_s),
      gate_sq_(fusion.params_.gate_sigma * fusion.params_.gate_sigma),
      n_(fusion.tracks_.size()),
      merged_(n_, false),
      position_(n_),
      trace_(n_),
      paired_(n_, false),
      moved_(n_, false) {
  for (std::size_t k = 0; k < n_; ++k) measure(k);
  listPairs();
}

void GlobalFusion::MergePass::measure(std::size_t k) {
  const Covariance2 p = tracks_[k].filter.positionCovariance();
  position_[k] = tracks_[k].filter.position();
  trace_[k] = p.xx + p.yy + tracks_[k].last_measurement_m2.xx + tracks_[k].last_measurement_m2.yy;
}

void GlobalFusion::MergePass::listPairs() {
  std::unordered_map<std::uint64_t, std::size_t> index_of;
  for (std::size_t k = 0; k < n_; ++k) index_of[tracks_[k].id] = k;
  pairs_ = unruledPairs(position_, trace_, gate_sq_);
  for (const auto& [key, since] : fusion_.duplicate_since_) {
    const auto a = index_of.find(key.first), b = index_of.find(key.second);
    if (a == index_of.end() || b == index_of.end() || a->second == b->second) continue;
    paired_[a->second] = paired_[b->second] = true;
    pairs_.push_back({std::min(a->second, b->second), std::max(a->second, b->second)});
  }
  std::sort(pairs_.begin(), pairs_.end());
  pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
}

void GlobalFusion::MergePass::run() {
  for (std::size_t i = 0; i < n_; ++i) {
    std::size_t last = i;
    while (!merged_[i]) {
      const std::size_t j = nextPartner(i, last);
      if (j >= n_) break;
      visit(i, j);
      last = j;
    }
    while (next_ < pairs_.size() && pairs_[next_].first == i) ++next_;
  }
}

std::size_t GlobalFusion::MergePass::nextPartner(std::size_t i, std::size_t last) {
  while (next_ < pairs_.size() && pairs_[next_].first == i && pairs_[next_].second <= last) ++next_;
  if (moved_[i]) return last + 1;
  std::size_t j = n_;
  if (next_ < pairs_.size() && pairs_[next_].first == i) j = pairs_[next_].second;
  for (const std::size_t m : moved_list_)
    if (m > last && m < j) j = m;
  return j;
}

void GlobalFusion::MergePass::visit(std::size_t i, std::size_t j) {
  const GlobalTrack& a = tracks_[i];
  const GlobalTrack& b = tracks_[j];
  // Tentative tracks too: one person whom two cameras place beyond each other's gate is two
  // candidates, each supported by one camera and each kept from confirmation by the other
  // camera, which sees the place (confirm_across_views). Cameras in step once got them
  // confirmed together by chance; merged, the person has the two cameras' support.
  if (merged_[i] || merged_[j]) return;
  auto& duplicate_since = fusion_.duplicate_since_;
  const auto key = std::pair{std::min(a.id, b.id), std::max(a.id, b.id)};
  if (ruledOut(position_[i], position_[j], trace_[i], trace_[j], gate_sq_)) {
    if (paired_[i] && paired_[j]) duplicate_since.erase(key);
    return;
  }
  const Covariance2 spread = b.filter.positionCovariance() + a.last_measurement_m2 + b.last_measurement_m2;
  const bool close = a.filter.mahalanobisSq(b.filter.position(), spread) <= gate_sq_;
  bool one_camera_sees_both = false;
  for (const int c : a.support)
    one_camera_sees_both = one_camera_sees_both || std::find(b.support.begin(), b.support.end(), c) != b.support.end();
  if (!close || one_camera_sees_both) {
    duplicate_since.erase(key);
    return;
  }
  // Evidence only while cameras' latest beliefs have both; one that all missed leaves the clock.
  if (a.support.empty() || b.support.empty()) return;
  const auto since = duplicate_since.try_emplace(key, stamp_s_).first;
  paired_[i] = paired_[j] = true;
  if (stamp_s_ - since->second < fusion_.params_.merge_after_s) return;
  duplicate_since.erase(since);
  merge(i, j);
}

void GlobalFusion::MergePass::merge(std::size_t i, std::size_t j) {
  const bool i_older = tracks_[i].born_s <= tracks_[j].born_s;
  const std::size_t kept = i_older ? i : j;
  GlobalTrack& keep = tracks_[kept];
  const GlobalTrack& gone = tracks_[i_older ? j : i];
  // The two estimates come from different cameras: fused as independent measurements.
  keep.filter.correct(gone.filter.position(), gone.filter.positionCovariance());
  for (const int c : gone.cameras)
    if (std::find(keep.cameras.begin(), keep.cameras.end(), c) == keep.cameras.end()) keep.cameras.push_back(c);
  for (const int c : gone.support)
    if (std::find(keep.support.begin(), keep.support.end(), c) == keep.support.end())
      keep.support.insert(std::upper_bound(keep.support.begin(), keep.support.end(), c), c);
  for (const auto& [c, hits] : gone.hits) keep.hits[c] = std::max(keep.hits[c], hits);
  merged_[i_older ? j : i] = true;
  measure(kept);  // the kept track moved: the bound no longer speaks for its pairs
  moved_[kept] = true;
  moved_list_.push_back(kept);
}

void GlobalFusion::mergeDuplicates(double stamp_s) {
  if (!(params_.merge_after_s > 0)) return;
  MergePass pass(*this, stamp_s);
  pass.run();
  std::size_t index = 0;
  std::erase_if(tracks_, [&](const GlobalTrack&) { return pass.merged(index++); });
}

}  // namespace intent::tracking
