#include "metrics/clear_mot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "metrics/hungarian.h"

namespace intent::metrics {
namespace {

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> value(0.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = 1 + trial % 5, cols = 1 + (trial / 5) % 5;
    std::vector<double> cost(rows * cols);
    for (double& c : cost) c = value(rng);
    const auto assign = minCostAssignment(cost, rows, cols);
    double got = 0.0;
    std::vector<bool> used(cols, false);
    std::size_t assigned = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      if (assign[r] < 0) continue;
      ASSERT_FALSE(used[static_cast<std::size_t>(assign[r])]);
      used[static_cast<std::size_t>(assign[r])] = true;
      got += cost[r * cols + static_cast<std::size_t>(assign[r])];
      ++assigned;
    }
    ASSERT_EQ(assigned, std::min(rows, cols));
    // Brute force over injective maps of the smaller side.
    double best = 1e18;
    std::vector<std::size_t> perm(std::max(rows, cols));
    std::iota(perm.begin(), perm.end(), 0);
    do {
      double total = 0.0;
      if (rows <= cols)
        for (std::size_t r = 0; r < rows; ++r) total += cost[r * cols + perm[r]];
      else
        for (std::size_t c = 0; c < cols; ++c) total += cost[perm[c] * cols + c];
      best = std::min(best, total);
    } while (std::next_permutation(perm.begin(), perm.end()));
    ASSERT_NEAR(got, best, 1e-9) << rows << "x" << cols;
  }
}

TEST(GatedAssignment, NeverMatchesBeyondTheGateAndPrefersMorePairsInside) {
  // Row 0 is nearest column 0, but taking it would leave row 1 (only column 0 in its gate)
  // unmatched: two pairs in the gate beat one cheaper pair.
  const std::vector<double> d{0.1, 0.9,   // row 0
                              0.5, 5.0};  // row 1
  const auto a = gatedAssignment(d, 2, 2, 1.0);
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(a[1], 0);
  const auto far = gatedAssignment({3.0, 4.0}, 1, 2, 1.0);
  EXPECT_EQ(far[0], -1);
}

Frame frame(std::int64_t n, std::vector<FrameObject> gt, std::vector<FrameObject> hyp) {
  return {n, std::move(gt), std::move(hyp)};
}

TEST(ClearMot, PerfectTrackingScoresFull) {
  std::vector<Frame> frames;
  for (int n = 1; n <= 10; ++n)
    frames.push_back(frame(n, {{1, {0.1 * n, 0}}, {2, {5, 0.1 * n}}}, {{7, {0.1 * n, 0}}, {8, {5, 0.1 * n}}}));
  const ClearMotResult r = evaluateClearMot(frames);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_DOUBLE_EQ(r.motp, 100.0);
  EXPECT_DOUBLE_EQ(r.idf1, 1.0);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_EQ(r.mostly_tracked, 2u);
  EXPECT_EQ(r.ground_truth, 20u);
}

TEST(ClearMot, CountsMissesFalseAlarmsAndTheGate) {
  std::vector<Frame> frames{
      frame(1, {{1, {0, 0}}}, {{5, {0.99, 0}}}),              // matched at 0.99 m
      frame(2, {{1, {0, 0}}}, {{5, {1.01, 0}}}),              // beyond the gate: FN + FP
      frame(3, {{1, {0, 0}}, {2, {9, 9}}}, {{5, {0.5, 0}}}),  // gt 2 missed
  };
  const ClearMotResult r = evaluateClearMot(frames);
  EXPECT_EQ(r.matches, 2u);
  EXPECT_EQ(r.false_negatives, 2u);
  EXPECT_EQ(r.false_positives, 1u);
  EXPECT_EQ(r.id_switches, 0u);
  EXPECT_NEAR(r.mota, 1.0 - 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(r.motp, (1.0 - (0.99 + 0.5) / 2.0) * 100.0, 1e-9);
}

TEST(ClearMot, AnIdentitySwapCountsOneSwitchPerTruth) {
  std::vector<Frame> frames;
  for (int n = 1; n <= 4; ++n) frames.push_back(frame(n, {{1, {0, 0}}, {2, {3, 0}}}, {{10, {0, 0}}, {20, {3, 0}}}));
  for (int n = 5; n <= 8; ++n) frames.push_back(frame(n, {{1, {0, 0}}, {2, {3, 0}}}, {{20, {0, 0}}, {10, {3, 0}}}));
  const ClearMotResult r = evaluateClearMot(frames);
  EXPECT_EQ(r.id_switches, 2u);
  EXPECT_NEAR(r.mota, 1.0 - 2.0 / 16.0, 1e-12);
  EXPECT_NEAR(r.idf1, 0.5, 1e-12);  // each truth keeps one hypothesis for half its frames
}

TEST(ClearMot, LastFramesMatchIsKeptWhileItStaysInTheGate) {
  // Hypothesis 20 drifts past 10's position; gt 1 stays with 20 as long as 20 is within 1 m,
  // even though 10 is closer: no switch.
  std::vector<Frame> frames{
      frame(1, {{1, {0, 0}}}, {{20, {0.1, 0}}, {10, {3, 0}}}),
      frame(2, {{1, {0, 0}}}, {{20, {0.8, 0}}, {10, {0.05, 0}}}),
      frame(3, {{1, {0, 0}}}, {{20, {1.5, 0}}, {10, {0.05, 0}}}),  // now 20 is out: switch to 10
  };
  const ClearMotResult r = evaluateClearMot(frames);
  EXPECT_EQ(r.id_switches, 1u);
  EXPECT_EQ(r.false_positives, 3u);  // the unmatched one in every frame
}

TEST(ClearMot, ReportsEachFramesPairs) {
  // Frame 2: truth 1 keeps hypothesis 20 (still inside the gate) although 10 is closer; truth 2
  // has nobody within 1 m.
  const std::vector<Frame> frames{
      frame(1, {{1, {0, 0}}}, {{20, {0.1, 0}}}),
      frame(2, {{1, {0, 0}}, {2, {9, 9}}}, {{10, {0.05, 0}}, {20, {0.8, 0}}}),
  };
  std::vector<FrameMatching> matching{{{7, 7, 7}}};  // stale content is replaced
  const ClearMotResult r = evaluateClearMot(frames, {}, &matching);
  ASSERT_EQ(matching.size(), 2u);
  EXPECT_EQ(matching[0].truth_to_hypothesis, std::vector<int>{0});
  EXPECT_EQ(matching[1].truth_to_hypothesis, (std::vector<int>{1, -1}));
  EXPECT_EQ(r.false_positives, 1u);
}

TEST(ClearMot, RejectsDuplicateIdsAndFramesOutOfOrder) {
  EXPECT_THROW(evaluateClearMot({frame(1, {{1, {0, 0}}, {1, {1, 0}}}, {})}), std::invalid_argument);
  EXPECT_THROW(evaluateClearMot({frame(2, {}, {}), frame(1, {}, {})}), std::invalid_argument);
}

}  // namespace
}  // namespace intent::metrics
