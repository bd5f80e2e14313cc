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

// What the evaluation carries from frame to frame.
struct Tally {
  std::unordered_map<std::int64_t, std::int64_t> previous_frame;  // gt -> hyp, last frame's matches
  std::unordered_map<std::int64_t, std::int64_t> last_matched;    // gt -> hyp, ever
  std::map<std::int64_t, std::size_t> truth_frames, truth_matched;
  std::map<std::int64_t, std::size_t> hyp_frames;
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> co_present;  // within the gate
};

// Each trajectory's frames, and each pair's frames within the gate: what MT/ML and IDF1 count.
void tallyPresence(const Frame& frame, double gate, Tally& tally) {
  for (const FrameObject& g : frame.truth) ++tally.truth_frames[g.id];
  for (const FrameObject& h : frame.hypotheses) ++tally.hyp_frames[h.id];
  for (const FrameObject& g : frame.truth)
    for (const FrameObject& h : frame.hypotheses)
      if (norm(g.position - h.position) <= gate) ++tally.co_present[{g.id, h.id}];
}

// The frame's pairs: for each ground-truth object the index of its hypothesis, -1 for a miss;
// hyp_taken (one per hypothesis, all false on entry) marks the matched hypotheses.
std::vector<int> matchFrame(const Frame& frame, const std::unordered_map<std::int64_t, std::int64_t>& previous_frame,
                            double gate, std::vector<bool>& hyp_taken) {
  const auto& gt = frame.truth;
  const auto& hyp = frame.hypotheses;
  std::vector<int> gt_match(gt.size(), -1);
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
  return gt_match;
}

// 3. The frame's matches, misses, false positives and identity switches; its pairs become the
// previous frame's.
void countFrame(const Frame& frame, const std::vector<int>& gt_match, const std::vector<bool>& hyp_taken, Tally& tally,
                ClearMotResult& r) {
  const auto& gt = frame.truth;
  const auto& hyp = frame.hypotheses;
  std::unordered_map<std::int64_t, std::int64_t> this_frame;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    if (gt_match[i] < 0) {
      ++r.false_negatives;
      continue;
    }
    const FrameObject& h = hyp[static_cast<std::size_t>(gt_match[i])];
    ++r.matches;
    ++tally.truth_matched[gt[i].id];
    r.distance_sum_m += norm(gt[i].position - h.position);
    const auto last = tally.last_matched.find(gt[i].id);
    if (last != tally.last_matched.end() && last->second != h.id) ++r.id_switches;
    tally.last_matched[gt[i].id] = h.id;
    this_frame[gt[i].id] = h.id;
  }
  for (std::size_t j = 0; j < hyp.size(); ++j)
    if (!hyp_taken[j]) ++r.false_positives;
  tally.previous_frame = std::move(this_frame);
}

// MT / PT / ML: each ground-truth trajectory by the share of its frames it was matched in.
void countTrajectories(const Tally& tally, ClearMotResult& r) {
  r.truth_trajectories = tally.truth_frames.size();
  for (const auto& [id, n] : tally.truth_frames) {
    const auto matched = tally.truth_matched.find(id);
    const std::size_t frames_matched = matched == tally.truth_matched.end() ? 0 : matched->second;
    const double ratio = static_cast<double>(frames_matched) / static_cast<double>(n);
    if (ratio >= 0.8) ++r.mostly_tracked;
    else if (ratio <= 0.2) ++r.mostly_lost;
    else ++r.partially_tracked;
  }
}

// IDF1: one-to-one trajectory matching maximising frames where the pair is within the gate.
double identityF1(const Tally& tally) {
  std::vector<std::int64_t> gt_ids, hyp_ids;
  for (const auto& [id, n] : tally.truth_frames) gt_ids.push_back(id);
  for (const auto& [id, n] : tally.hyp_frames) hyp_ids.push_back(id);
  std::size_t gt_total = 0, hyp_total = 0;
  for (const auto& [id, n] : tally.truth_frames) gt_total += n;
  for (const auto& [id, n] : tally.hyp_frames) hyp_total += n;
  double idtp = 0.0;
  if (!gt_ids.empty() && !hyp_ids.empty()) {
    std::map<std::int64_t, std::size_t> col;
    for (std::size_t j = 0; j < hyp_ids.size(); ++j) col[hyp_ids[j]] = j;
    std::map<std::int64_t, std::size_t> row;
    for (std::size_t i = 0; i < gt_ids.size(); ++i) row[gt_ids[i]] = i;
    std::vector<double> cost(gt_ids.size() * hyp_ids.size(), 0.0);
    for (const auto& [pair, n] : tally.co_present)
      cost[row[pair.first] * hyp_ids.size() + col[pair.second]] = -static_cast<double>(n);
    const std::vector<int> assign = minCostAssignment(cost, gt_ids.size(), hyp_ids.size());
    for (std::size_t i = 0; i < gt_ids.size(); ++i)
      if (assign[i] >= 0) idtp -= cost[i * hyp_ids.size() + static_cast<std::size_t>(assign[i])];
  }
  return gt_total + hyp_total > 0 ? 2.0 * idtp / static_cast<double>(gt_total + hyp_total) : 0.0;
}

}  // namespace

ClearMotResult evaluateClearMot(const std::vector<Frame>& frames, const ClearMotParams& params,
                                std::vector<FrameMatching>* matching) {
  if (!(params.threshold_m > 0.0)) throw std::invalid_argument("ClearMotParams.threshold_m must be > 0");
  const double gate = params.threshold_m;
  ClearMotResult r;
  Tally tally;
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
    r.ground_truth += frame.truth.size();
    tallyPresence(frame, gate, tally);
    std::vector<bool> hyp_taken(frame.hypotheses.size(), false);
    std::vector<int> gt_match = matchFrame(frame, tally.previous_frame, gate, hyp_taken);
    countFrame(frame, gt_match, hyp_taken, tally, r);
    if (matching) matching->push_back({std::move(gt_match)});
  }

  if (r.ground_truth > 0)
    r.mota = 1.0 - static_cast<double>(r.false_negatives + r.false_positives + r.id_switches) /
                       static_cast<double>(r.ground_truth);
  if (r.matches > 0) r.motp = (1.0 - r.distance_sum_m / static_cast<double>(r.matches) / gate) * 100.0;
  countTrajectories(tally, r);
  r.idf1 = identityF1(tally);
  return r;
}

}  // namespace intent::metrics
