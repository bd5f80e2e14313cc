#pragma once
// Minimum-cost assignment (Kuhn-Munkres with potentials, O(n^2 m)) for a rectangular cost
// matrix. Used for per-frame matching in CLEAR MOT and for IDF1's trajectory matching.

#include <cstddef>
#include <vector>

namespace intent::metrics {

// cost is rows x cols, row-major. Returns, for each row, the column assigned to it, or -1 when
// rows > cols leave it out. Every column is used at most once; the total cost is minimal.
// Deterministic: the same matrix gives the same assignment.
std::vector<int> minCostAssignment(const std::vector<double>& cost, std::size_t rows, std::size_t cols);

}  // namespace intent::metrics
