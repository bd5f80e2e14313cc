#include "metrics/error_breakdown.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

#include "geometry/polygon.h"

namespace intent::metrics {

namespace {

void count(ErrorCount& c, std::size_t views) {
  ++c.total;
  ++c.by_views[views];
}

}  // namespace

ErrorBreakdown breakDownErrors(const std::vector<Frame>& frames, const std::vector<FrameMatching>& matching,
                               const std::vector<std::vector<Vec2>>& footprints, const ErrorBreakdownParams& params) {
  if (frames.size() != matching.size()) throw std::invalid_argument("breakDownErrors: one matching per frame");
  if (footprints.empty())
    throw std::invalid_argument("breakDownErrors: no footprints (the annotated view comes first)");
  const std::size_t cameras = footprints.size();
  const auto views = [&](Vec2 p) {
    std::size_t k = 0;
    for (const auto& fp : footprints) k += insidePolygon(fp, p);
    return k;
  };
  ErrorBreakdown b;
  for (ErrorCount* c : {&b.fp_unannotated_span, &b.fp_outside_annotated, &b.fp_duplicate, &b.fp_displaced, &b.fp_far,
                        &b.fn_displaced, &b.fn_missed})
    c->by_views.assign(cameras + 1, 0);
  // Each truth's annotated frames, and the truth each hypothesis is matched to most often.
  std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> annotated;  // truth -> first, last frame
  std::map<std::int64_t, std::map<std::int64_t, std::size_t>> matched_to;   // hypothesis -> truth -> frames
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto& truth = frames[f].truth;
    if (matching[f].truth_to_hypothesis.size() != truth.size())
      throw std::invalid_argument("breakDownErrors: a matching does not fit its frame");
    for (std::size_t i = 0; i < truth.size(); ++i) {
      auto [span, fresh] = annotated.try_emplace(truth[i].id, frames[f].number, frames[f].number);
      span->second.first = std::min(span->second.first, frames[f].number);
      span->second.second = std::max(span->second.second, frames[f].number);
      if (const int j = matching[f].truth_to_hypothesis[i]; j >= 0)
        ++matched_to[frames[f].hypotheses[static_cast<std::size_t>(j)].id][truth[i].id];
    }
  }
  std::map<std::int64_t, std::int64_t> follows;  // hypothesis -> its truth
  for (const auto& [hyp, counts] : matched_to) {
    // Most frames wins; ties go to the smaller id, so the result does not depend on map order.
    std::int64_t best = 0;
    std::size_t most = 0;
    for (const auto& [truth, n] : counts)
      if (n > most) most = n, best = truth;
    follows[hyp] = best;
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto& truth = frames[f].truth;
    const auto& hyp = frames[f].hypotheses;
    const auto& pairs = matching[f].truth_to_hypothesis;
    std::vector<bool> hyp_matched(hyp.size(), false);
    for (const int j : pairs)
      if (j >= 0) hyp_matched[static_cast<std::size_t>(j)] = true;
    for (std::size_t j = 0; j < hyp.size(); ++j) {
      if (hyp_matched[j]) continue;
      const Vec2 p = hyp[j].position;
      const std::size_t k = views(p);
      if (const auto it = follows.find(hyp[j].id); it != follows.end()) {
        const auto& [first, last] = annotated.at(it->second);
        if (frames[f].number < first || frames[f].number > last) {
          count(b.fp_unannotated_span, k);
          continue;
        }
      }
      if (!insidePolygon(footprints.front(), p)) {
        count(b.fp_outside_annotated, k);
        continue;
      }
      bool near_matched = false, near_unmatched = false;
      for (std::size_t i = 0; i < truth.size(); ++i)
        if (norm(truth[i].position - p) <= params.near_m) (pairs[i] >= 0 ? near_matched : near_unmatched) = true;
      // A misplaced track of an unmatched person explains the error better than a duplicate.
      count(near_unmatched ? b.fp_displaced : near_matched ? b.fp_duplicate : b.fp_far, k);
    }
    for (std::size_t i = 0; i < truth.size(); ++i) {
      if (pairs[i] >= 0) continue;
      bool near = false;
      for (std::size_t j = 0; j < hyp.size(); ++j)
        near = near || (!hyp_matched[j] && norm(hyp[j].position - truth[i].position) <= params.near_m);
      count(near ? b.fn_displaced : b.fn_missed, views(truth[i].position));
    }
  }
  return b;
}

}  // namespace intent::metrics
