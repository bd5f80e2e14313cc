// gatedAssignment solves each group of rows and columns linked by pairs inside the gate on its
// own: it must find what one assignment over the whole matrix finds (as many pairs inside the
// gate, the same least total), on matrices with many small groups as on one big one.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "metrics/hungarian.h"

namespace intent::metrics {
namespace {

struct Outcome {
  int pairs = 0;
  double total = 0.0;
};

Outcome outcome(const std::vector<int>& assign, const std::vector<double>& d, std::size_t cols, double gate) {
  Outcome o;
  std::vector<bool> used(cols, false);
  for (std::size_t r = 0; r < assign.size(); ++r) {
    if (assign[r] < 0) continue;
    const auto c = static_cast<std::size_t>(assign[r]);
    EXPECT_FALSE(used[c]) << "column " << c << " used twice";
    used[c] = true;
    EXPECT_LE(d[r * cols + c], gate);
    ++o.pairs;
    o.total += d[r * cols + c];
  }
  return o;
}

// Distances between tracks scattered on a square floor of floor_m and detections each near the
// track stride * c (mod rows), jittered by up to noise_m; with alone_every > 0 every alone_every-th
// detection is anywhere instead. Row-major, rows x cols.
std::vector<double> floorScene(std::mt19937_64& rng, std::size_t rows, std::size_t cols, double floor_m, double noise_m,
                               std::size_t stride, std::size_t alone_every) {
  std::uniform_real_distribution<double> coord(0.0, floor_m), noise(-noise_m, noise_m);
  std::vector<double> tx(rows), ty(rows), cx(cols), cy(cols);
  for (std::size_t r = 0; r < rows; ++r) tx[r] = coord(rng), ty[r] = coord(rng);
  for (std::size_t c = 0; c < cols; ++c) {
    const std::size_t near = (c * stride) % rows;
    const bool alone = alone_every > 0 && c % alone_every == alone_every - 1;
    cx[c] = alone ? coord(rng) : tx[near] + noise(rng);
    cy[c] = alone ? coord(rng) : ty[near] + noise(rng);
  }
  std::vector<double> d(rows * cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) d[r * cols + c] = std::hypot(tx[r] - cx[c], ty[r] - cy[c]);
  return d;
}

// The whole matrix at once, as gatedAssignment did before it split the groups.
std::vector<int> whole(const std::vector<double>& d, std::size_t rows, std::size_t cols, double gate) {
  const double forbidden = 1e6 * gate * static_cast<double>(std::min(rows, cols) + 1);
  std::vector<double> cost(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) cost[k] = d[k] <= gate ? d[k] : forbidden;
  auto assign = minCostAssignment(cost, rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    if (assign[r] >= 0 && d[r * cols + static_cast<std::size_t>(assign[r])] > gate) assign[r] = -1;
  return assign;
}

TEST(GatedAssignment, GroupsGiveTheWholeMatrixOptimum) {
  std::mt19937_64 rng(18);
  for (int trial = 0; trial < 40; ++trial) {
    // Tracks on a floor, detections near some of them and a few alone: many small groups.
    const std::size_t rows = 30 + trial * 5, cols = rows / 3 + 2;
    const std::vector<double> d = floorScene(rng, rows, cols, 40.0, 0.6, 7, 5);
    const double gate = 1.0;
    const Outcome split = outcome(gatedAssignment(d, rows, cols, gate), d, cols, gate);
    const Outcome all = outcome(whole(d, rows, cols, gate), d, cols, gate);
    EXPECT_EQ(split.pairs, all.pairs) << "trial " << trial;
    EXPECT_NEAR(split.total, all.total, 1e-9) << "trial " << trial;
    EXPECT_GT(split.pairs, 0);
  }
}

// The groups one by one as gatedAssignment found them before it took sparse pairs: a vector of
// members per possible group, the dense matrix scanned for links.
std::vector<int> groupsAsBefore(const std::vector<double>& distance, std::size_t rows, std::size_t cols, double gate) {
  std::vector<std::size_t> parent(rows + cols);
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  const auto root = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      if (distance[r * cols + c] <= gate) {
        const std::size_t a = root(r), b = root(rows + c);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
  std::vector<std::vector<std::size_t>> group_rows(rows + cols), group_cols(rows + cols);
  for (std::size_t r = 0; r < rows; ++r) group_rows[root(r)].push_back(r);
  for (std::size_t c = 0; c < cols; ++c) group_cols[root(rows + c)].push_back(c);
  std::vector<int> assign(rows, -1);
  for (std::size_t g = 0; g < rows + cols; ++g) {
    const auto& gr = group_rows[g];
    const auto& gc = group_cols[g];
    if (gr.empty() || gc.empty()) continue;
    const double forbidden = 1e6 * gate * static_cast<double>(std::min(gr.size(), gc.size()) + 1);
    std::vector<double> cost(gr.size() * gc.size());
    for (std::size_t a = 0; a < gr.size(); ++a)
      for (std::size_t b = 0; b < gc.size(); ++b) {
        const double d = distance[gr[a] * cols + gc[b]];
        cost[a * gc.size() + b] = d <= gate ? d : forbidden;
      }
    const std::vector<int> sub = minCostAssignment(cost, gr.size(), gc.size());
    for (std::size_t a = 0; a < gr.size(); ++a) {
      if (sub[a] < 0) continue;
      const std::size_t c = gc[static_cast<std::size_t>(sub[a])];
      if (distance[gr[a] * cols + c] <= gate) assign[gr[a]] = static_cast<int>(c);
    }
  }
  return assign;
}

// The sparse form gives the earlier dense form's assignment itself (not only as good a one), whatever
// the order of the pairs and with pairs beyond the gate among them.
TEST(GatedAssignment, SparsePairsGiveTheDenseAssignment) {
  std::mt19937_64 rng(18);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t rows = 20 + trial * 3, cols = rows / 2 + 1;
    const std::vector<double> d = floorScene(rng, rows, cols, 30.0, 0.7, 5, 0);
    std::vector<GatedPair> pairs;
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        if (d[r * cols + c] <= 1.5) pairs.push_back({r, c, d[r * cols + c]});
    std::shuffle(pairs.begin(), pairs.end(), rng);
    const auto before = groupsAsBefore(d, rows, cols, 1.0);
    EXPECT_EQ(sparseGatedAssignment(pairs, rows, cols, 1.0), before) << "trial " << trial;
    EXPECT_EQ(gatedAssignment(d, rows, cols, 1.0), before) << "trial " << trial;
  }
  EXPECT_EQ(sparseGatedAssignment(std::vector<GatedPair>{}, 3, 2, 1.0), (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(sparseGatedAssignment(std::vector<GatedPair>{{1, 0, 0.5}, {0, 0, 2.0}}, 2, 1, 1.0),
            (std::vector<int>{-1, 0}));
}

// The least of (distances of the pairs + gate for each column left out) over every partial
// matching inside the gate, by trying them all (rows x cols small). Up to a constant this is the
// distances plus gate for every pair fewer.
double leastWithNonAssignmentCost(const std::vector<double>& d, std::size_t rows, std::size_t cols, double gate,
                                  std::size_t row = 0, std::vector<bool> used = {}) {
  if (used.empty()) used.assign(cols, false);
  if (row == rows) return static_cast<double>(std::count(used.begin(), used.end(), false)) * gate;
  double best = leastWithNonAssignmentCost(d, rows, cols, gate, row + 1, used);
  for (std::size_t c = 0; c < cols; ++c) {
    if (used[c] || d[row * cols + c] > gate) continue;
    used[c] = true;
    best = std::min(best, d[row * cols + c] + leastWithNonAssignmentCost(d, rows, cols, gate, row + 1, used));
    used[c] = false;
  }
  return best;
}

// Without most_pairs_first, a pair at the gate's edge is not taken only to make one match more:
// two tracks each 0.9 from their own component, track 0 0.1 from track 1's: track 0 takes the
// near one and the rest stay unexplained (0.1 + 1 < 0.9 + 0.9). On random scenes its total
// (distances + gate per column left out) is the least over all matchings, tried exhaustively.
TEST(GatedAssignment, WithANonAssignmentCostAPairIsMatchedOnlyWhereItPays) {
  const std::vector<double> chain = {0.9, 0.1, 5.0, 0.9};
  EXPECT_EQ(gatedAssignment(chain, 2, 2, 1.0), (std::vector<int>{0, 1}));
  std::vector<GatedPair> pairs{{0, 0, 0.9}, {0, 1, 0.1}, {1, 1, 0.9}};
  EXPECT_EQ(sparseGatedAssignment(pairs, 2, 2, 1.0, false), (std::vector<int>{1, -1}));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> distance(0.0, 1.6);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t rows = 1 + trial % 4, cols = 1 + (trial / 4) % 4;
    std::vector<double> d(rows * cols);
    pairs.clear();
    for (std::size_t k = 0; k < d.size(); ++k) {
      d[k] = distance(rng);
      if (d[k] <= 1.0) pairs.push_back({k / cols, k % cols, d[k]});
    }
    const auto assign = sparseGatedAssignment(pairs, rows, cols, 1.0, false);
    const Outcome o = outcome(assign, d, cols, 1.0);
    const double total = o.total + static_cast<double>(cols - static_cast<std::size_t>(o.pairs)) * 1.0;
    EXPECT_NEAR(total, leastWithNonAssignmentCost(d, rows, cols, 1.0), 1e-9) << "trial " << trial;
  }
}

TEST(GatedAssignment, NothingInsideTheGateMatchesNothing) {
  const std::vector<double> d = {5, 6, 7, 8};
  EXPECT_EQ(gatedAssignment(d, 2, 2, 1.0), (std::vector<int>{-1, -1}));
  EXPECT_TRUE(gatedAssignment({}, 0, 3, 1.0).empty());
  EXPECT_EQ(gatedAssignment({}, 2, 0, 1.0), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace intent::metrics
