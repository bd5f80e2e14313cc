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

std::vector<int> gatedAssignment(const std::vector<double>& distance, std::size_t rows, std::size_t cols, double gate) {
  assert(distance.size() == rows * cols);
  std::vector<GatedPair> pairs;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c)
      if (distance[r * cols + c] <= gate) pairs.push_back({r, c, distance[r * cols + c]});
  return sparseGatedAssignment(pairs, rows, cols, gate);
}

std::vector<int> sparseGatedAssignment(std::span<const GatedPair> all_pairs, std::size_t rows, std::size_t cols,
                                       double gate, bool most_pairs_first) {
  // Pairs beyond the gate never match, so rows and columns fall apart into groups linked by no
  // pair inside it (the gate graph's connected components), and the objective (most pairs, then
  // least distance) adds up over the groups: each is solved on its own. A site of 1000 people
  // whose camera sees 60 of them is then many small problems instead of one 1000 x 60.
  std::vector<GatedPair> pairs;
  for (const GatedPair& p : all_pairs) {
    assert(p.row < rows && p.col < cols);
    if (p.distance <= gate) pairs.push_back(p);
  }
  std::vector<std::size_t> parent(rows + cols);
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = k;
  const auto root = [&](std::size_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  // A group's root is its smallest member (the larger root always joins the smaller).
  for (const GatedPair& p : pairs) {
    const std::size_t a = root(p.row), b = root(rows + p.col);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  // Members of each group, rows then columns, each in increasing order, groups by their root;
  // a row or column in no pair is alone in its group and has nothing inside its gate.
  std::vector<std::pair<std::size_t, std::size_t>> members;  // (root, member: row, or rows + column)
  std::vector<bool> paired(rows + cols, false);
  for (const GatedPair& p : pairs) paired[p.row] = paired[rows + p.col] = true;
  for (std::size_t k = 0; k < rows + cols; ++k)
    if (paired[k]) members.push_back({root(k), k});
  std::sort(members.begin(), members.end());
  std::sort(pairs.begin(), pairs.end(),
            [&](const GatedPair& a, const GatedPair& b) { return root(a.row) < root(b.row); });
  // Where each member sits in its group's matrix.
  std::vector<std::size_t> slot(rows + cols, 0);
  std::vector<int> assign(rows, -1);
  std::vector<double> cost;
  std::vector<bool> allowed;
  std::size_t next_pair = 0;
  for (std::size_t begin = 0; begin < members.size();) {
    const std::size_t group = members[begin].first;
    std::size_t end = begin;
    std::vector<std::size_t> gr, gc;
    for (; end < members.size() && members[end].first == group; ++end) {
      const std::size_t k = members[end].second;
      if (k < rows) slot[k] = gr.size(), gr.push_back(k);
      else slot[k] = gc.size(), gc.push_back(k - rows);
    }
    begin = end;
    const double forbidden =
        most_pairs_first ? 1e6 * gate * static_cast<double>(std::min(gr.size(), gc.size()) + 1) : gate;
    cost.assign(gr.size() * gc.size(), forbidden);
    allowed.assign(cost.size(), false);
    for (; next_pair < pairs.size() && root(pairs[next_pair].row) == group; ++next_pair) {
      const GatedPair& p = pairs[next_pair];
      const std::size_t k = slot[p.row] * gc.size() + slot[rows + p.col];
      cost[k] = p.distance;
      allowed[k] = true;
    }
    const std::vector<int> sub = minCostAssignment(cost, gr.size(), gc.size());
    for (std::size_t a = 0; a < gr.size(); ++a)
      if (sub[a] >= 0 && allowed[a * gc.size() + static_cast<std::size_t>(sub[a])])
        assign[gr[a]] = static_cast<int>(gc[static_cast<std::size_t>(sub[a])]);
  }
  return assign;
}

}  // namespace intent::metrics
