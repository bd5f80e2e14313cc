#pragma once
// Minimum-cost assignment (Kuhn-Munkres with potentials, O(n^2 m)) for a rectangular cost
// matrix. Used for per-frame matching in CLEAR MOT and for IDF1's trajectory matching.

#include <cstddef>
#include <span>
#include <vector>

namespace intent::metrics {

// cost is rows x cols, row-major. Returns, for each row, the column assigned to it, or -1 when
// rows > cols leave it out. Every column is used at most once; the total cost is minimal.
// Deterministic: the same matrix gives the same assignment.
std::vector<int> minCostAssignment(const std::vector<double>& cost, std::size_t rows, std::size_t cols);

// Matching under a gate: for each row, the column it is matched to, or -1. distance is
// rows x cols, row-major; a pair farther than gate is never matched, and among the matchings
// with the most pairs inside the gate the total distance is minimal. (Pairs beyond the gate get
// a cost larger than any sum of allowed ones and are dropped afterwards.)
std::vector<int> gatedAssignment(const std::vector<double>& distance, std::size_t rows, std::size_t cols, double gate);

// One pair of a sparse distance matrix.
struct GatedPair {
  std::size_t row;
  std::size_t col;
  double distance;
};

// The same matching when only some pairs are given: the result of the dense gatedAssignment on
// the rows x cols matrix that has these distances and every other pair beyond the gate. Each
// (row, col) at most once, in any order. For a camera's few dozen components against a
// thousand tracks, the pairs inside the gate are a few dozen too.
// most_pairs_first false: no preference for more pairs; a row and a column left unmatched cost
// `gate` together, so the matching minimises the distances of its pairs plus gate for every
// pair it leaves out (global nearest neighbour with a non-assignment cost): a pair matched at
// the gate's edge is never taken just to make one match more.
std::vector<int> sparseGatedAssignment(std::span<const GatedPair> pairs, std::size_t rows, std::size_t cols,
                                       double gate, bool most_pairs_first = true);

}  // namespace intent::metrics
