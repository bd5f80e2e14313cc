#include "metrics/clear_mot.h"

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "metrics/hungarian.h"

namespace intent::metrics {

namespace {

void checkUnique(const std::vector<FrameObject>& objects, std::int64_t frame, const char* what) {
  std::set<std::int64_t> ids;
  for (const FrameObject& o : objects)
    if (!ids.insert(o.id).second)
      throw std::invalid_argument("frame " + std::to_string(frame) + ": " + what + " id " + std::to_string(o.id) +
                                  " appears twice");
}

}  // namespace

ClearMotResult evaluateClearMot(const std::vector<Frame>& frames, const ClearMotParams& params,
                                std::vector<FrameMatching>* matching) {
  if (!(params.threshold_m > 0.0)) throw std::invalid_argument("ClearMotParams.threshold_m must be > 0");
  const double gate = params.threshold_m;
  ClearMotResult r;
  std::unordered_map<std::int64_t, std::int64_t> previous_frame;  // gt -> hyp, last frame's matches
  std::unordered_map<std::int64_t, std::int64_t> last_matched;    // gt -> hyp, ever
  std::map<std::int64_t, std::size_t> truth_frames, truth_matched;
  std::map<std::int64_t, std::size_t> hyp_frames;
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> co_present;  // within the gate
  std::int64_t last_number = 0;
  if (matching) matching->clear();

  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Frame& frame = frames[f];
    if (f > 0 && frame.number <= last_number)
      throw std::invalid_argument("frames must increase: " + std::to_string(frame.number) + " after " +
                                  std::to_string(last_number));
    last_number = frame.number;
    checkUnique(frame.truth, frame.number, "ground-truth");
    checkUnique(frame.hypotheses, frame.number, "hypothesis");
    ++r.frames;
    const auto& gt = frame.truth;
    const auto& hyp = frame.hypotheses;
    r.ground_truth += gt.size();
    for (const FrameObject& g : gt) ++truth_frames[g.id];
    for (const FrameObject& h : hyp) ++hyp_frames[h.id];
    for (const FrameObject& g : gt)
      for (const FrameObject& h : hyp)
        if (norm(g.position - h.position) <= gate) ++co_present[{g.id, h.id}];

    std::vector<int> gt_match(gt.size(), -1);
    std::vector<bool> hyp_taken(hyp.size(), false);
    // 1. Keep last frame's pairs that are still within the gate.
    for (std::size_t i = 0; i < gt.size(); ++i) {
      const auto it = previous_frame.find(gt[i].id);
      if (it == previous_frame.end()) continue;
      for (std::size_t j = 0; j < hyp.size(); ++j) {
        if (hyp[j].id != it->second || hyp_taken[j]) continue;
        if (norm(gt[i].position - hyp[j].position) <= gate) {
          gt_match[i] = static_cast<int>(j);
          hyp_taken[j] = true;
        }
      }
    }
    // 2. Hungarian on the rest, within the gate.
    std::vector<std::size_t> free_gt, free_hyp;
    for (std::size_t i = 0; i < gt.size(); ++i)
      if (gt_match[i] < 0) free_gt.push_back(i);
    for (std::size_t j = 0; j < hyp.size(); ++j)
      if (!hyp_taken[j]) free_hyp.push_back(j);
    std::vector<double> distance(free_gt.size() * free_hyp.size());
    for (std::size_t a = 0; a < free_gt.size(); ++a)
      for (std::size_t b = 0; b < free_hyp.size(); ++b)
        distance[a * free_hyp.size() + b] = norm(gt[free_gt[a]].position - hyp[free_hyp[b]].position);
    const std::vector<int> assign = gatedAssignment(distance, free_gt.size(), free_hyp.size(), gate);
    for (std::size_t a = 0; a < free_gt.size(); ++a) {
      if (assign[a] < 0) continue;
      gt_match[free_gt[a]] = static_cast<int>(free_hyp[static_cast<std::size_t>(assign[a])]);
      hyp_taken[free_hyp[static_cast<std::size_t>(assign[a])]] = true;
    }
    // 3. Count.
    std::unordered_map<std::int64_t, std::int64_t> this_frame;
    for (std::size_t i = 0; i < gt.size(); ++i) {
      if (gt_match[i] < 0) {
        ++r.false_negatives;
        continue;
      }
      const FrameObject& h = hyp[static_cast<std::size_t>(gt_match[i])];
      ++r.matches;
      ++truth_matched[gt[i].id];
      r.distance_sum_m += norm(gt[i].position - h.position);
      const auto last = last_matched.find(gt[i].id);
      if (last != last_matched.end() && last->second != h.id) ++r.id_switches;
      last_matched[gt[i].id] = h.id;
      this_frame[gt[i].id] = h.id;
    }
    for (std::size_t j = 0; j < hyp.size(); ++j)
      if (!hyp_taken[j]) ++r.false_positives;
    previous_frame = std::move(this_frame);
    if (matching) matching->push_back({std::move(gt_match)});
  }

  if (r.ground_truth > 0)
    r.mota = 1.0 - static_cast<double>(r.false_negatives + r.false_positives + r.id_switches) /
                       static_cast<double>(r.ground_truth);
  if (r.matches > 0) r.motp = (1.0 - r.distance_sum_m / static_cast<double>(r.matches) / gate) * 100.0;

  r.truth_trajectories = truth_frames.size();
  for (const auto& [id, n] : truth_frames) {
    const double ratio = static_cast<double>(truth_matched[id]) / static_cast<double>(n);
    if (ratio >= 0.8) ++r.mostly_tracked;
    else if (ratio <= 0.2) ++r.mostly_lost;
    else ++r.partially_tracked;
  }

  // IDF1: one-to-one trajectory matching maximising frames where the pair is within the gate.
  std::vector<std::int64_t> gt_ids, hyp_ids;
  for (const auto& [id, n] : truth_frames) gt_ids.push_back(id);
  for (const auto& [id, n] : hyp_frames) hyp_ids.push_back(id);
  std::size_t gt_total = 0, hyp_total = 0;
  for (const auto& [id, n] : truth_frames) gt_total += n;
  for (const auto& [id, n] : hyp_frames) hyp_total += n;
  double idtp = 0.0;
  if (!gt_ids.empty() && !hyp_ids.empty()) {
    std::map<std::int64_t, std::size_t> col;
    for (std::size_t j = 0; j < hyp_ids.size(); ++j) col[hyp_ids[j]] = j;
    std::map<std::int64_t, std::size_t> row;
    for (std::size_t i = 0; i < gt_ids.size(); ++i) row[gt_ids[i]] = i;
    std::vector<double> cost(gt_ids.size() * hyp_ids.size(), 0.0);
    for (const auto& [pair, n] : co_present)
      cost[row[pair.first] * hyp_ids.size() + col[pair.second]] = -static_cast<double>(n);
    const std::vector<int> assign = minCostAssignment(cost, gt_ids.size(), hyp_ids.size());
    for (std::size_t i = 0; i < gt_ids.size(); ++i)
      if (assign[i] >= 0) idtp -= cost[i * hyp_ids.size() + static_cast<std::size_t>(assign[i])];
  }
  if (gt_total + hyp_total > 0) r.idf1 = 2.0 * idtp / static_cast<double>(gt_total + hyp_total);
  return r;
}

}  // namespace intent::metrics
