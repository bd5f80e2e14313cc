#include "metrics/hungarian.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace intent::metrics {

namespace {

// Rows <= cols. The classic shortest-augmenting-path formulation with row and column
// potentials; index 0 is a sentinel column.
std::vector<int> solve(const std::vector<double>& a, std::size_t n, std::size_t m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> p(m + 1, 0), way(m + 1, 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(m + 1, kInf);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const std::size_t i0 = p[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a[(i0 - 1) * m + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(n, -1);
  for (std::size_t j = 1; j <= m; ++j)
    if (p[j] != 0) row_to_col[p[j] - 1] = static_cast<int>(j - 1);
  return row_to_col;
}

}  // namespace

std::vector<int> minCostAssignment(const std::vector<double>& cost, std::size_t rows, std::size_t cols) {
  assert(cost.size() == rows * cols);
  if (rows == 0) return {};
  if (cols == 0) return std::vector<int>(rows, -1);
  if (rows <= cols) return solve(cost, rows, cols);
  // More rows than columns: solve the transpose, then invert.
  std::vector<double> t(cols * rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) t[c * rows + r] = cost[r * cols + c];
  const std::vector<int> col_to_row = solve(t, cols, rows);
  std::vector<int> row_to_col(rows, -1);
  for (std::size_t c = 0; c < cols; ++c)
    if (col_to_row[c] >= 0) row_to_col[static_cast<std::size_t>(col_to_row[c])] = static_cast<int>(c);
  return row_to_col;
}

std::vector<int> gatedAssignment(const std::vector<double>& distance, std::size_t rows, std::size_t cols,
                                 double gate) {
  assert(distance.size() == rows * cols);
  const double forbidden = 1e6 * gate * static_cast<double>(std::min(rows, cols) + 1);
  std::vector<double> cost(distance.size());
  for (std::size_t k = 0; k < distance.size(); ++k) cost[k] = distance[k] <= gate ? distance[k] : forbidden;
  std::vector<int> assign = minCostAssignment(cost, rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    if (assign[r] >= 0 && distance[r * cols + static_cast<std::size_t>(assign[r])] > gate) assign[r] = -1;
  return assign;
}

}  // namespace intent::metrics
