#include "tracking/neighbourhood.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

namespace intent::tracking {

std::vector<bool> aloneWithin(std::span<const Vec2> points, double distance_m) {
  std::vector<bool> alone(points.size(), true);
  if (!(distance_m > 0.0) || points.size() < 2) return alone;
  // Cells a hair wider than the distance: two points closer than it are in neighbouring cells
  // whatever the rounding of the division.
  const double width = distance_m * (1.0 + 1e-9);
  using Cell = std::pair<std::int64_t, std::int64_t>;
  const auto cell = [&](Vec2 p) -> std::optional<Cell> {
    const double cx = std::floor(p.x / width), cy = std::floor(p.y / width);
    if (!(std::abs(cx) < 1e15 && std::abs(cy) < 1e15)) return std::nullopt;  // not finite, or off any grid
    return Cell{static_cast<std::int64_t>(cx), static_cast<std::int64_t>(cy)};
  };
  // The points sorted by cell (column, then row): the three cells (cx + dx, cy - 1 .. cy + 1)
  // of a column are one contiguous run, found by one binary search. No allocation per cell (a
  // hash map of cells cost more than the distance tests at 1000 tracks, once per camera).
  struct Entry {
    Cell cell;
    std::size_t index;
  };
  std::vector<Entry> sorted;
  sorted.reserve(points.size());
  std::vector<std::size_t> off_grid;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (const auto c = cell(points[i])) sorted.push_back({*c, i});
    else off_grid.push_back(i);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const Entry& a, const Entry& b) { return a.cell != b.cell ? a.cell < b.cell : a.index < b.index; });
  const auto close = [&](std::size_t i, std::size_t k) { return k != i && norm(points[i] - points[k]) < distance_m; };
  for (const std::size_t i : off_grid)  // rare: compared with everyone, as the all-pairs loop did
    for (std::size_t k = 0; k < points.size(); ++k)
      if (close(i, k)) alone[i] = alone[k] = false;
  const auto before = [](const Entry& e, const Cell& c) { return e.cell < c; };
  for (const Entry& e : sorted) {
    const std::size_t i = e.index;
    if (!alone[i]) continue;
    for (std::int64_t dx = -1; dx <= 1 && alone[i]; ++dx) {
      const Cell first{e.cell.first + dx, e.cell.second - 1}, last{e.cell.first + dx, e.cell.second + 1};
      for (auto it = std::lower_bound(sorted.begin(), sorted.end(), first, before);
           it != sorted.end() && it->cell <= last; ++it)
        if (close(i, it->index)) {
          alone[i] = false;
          break;
        }
    }
  }
  return alone;
}

std::vector<bool> aloneAmong(std::span<const Vec2> points, std::span<const std::size_t> queries, double distance_m) {
  std::vector<bool> alone(queries.size(), true);
  if (!(distance_m > 0.0) || points.size() < 2) return alone;
  const auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  // A point that is not finite is never closer than the distance to anything (its difference
  // is infinite or NaN), so it neither has nor is a neighbour.
  double min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  for (const std::size_t q : queries) {
    const Vec2 p = points[q];
    if (!finite(p)) continue;
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  if (!(min_x <= max_x)) return alone;
  // A hair wider than the distance: a point kept out is farther than it from every query
  // whatever the rounding of these bounds.
  const double margin = distance_m * (1.0 + 1e-9);
  min_x -= margin, max_x += margin, min_y -= margin, max_y += margin;
  std::vector<std::size_t> near;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2 p = points[k];
    if (p.x >= min_x && p.x <= max_x && p.y >= min_y && p.y <= max_y) near.push_back(k);
  }
  for (std::size_t n = 0; n < queries.size(); ++n) {
    const std::size_t i = queries[n];
    for (const std::size_t k : near)
      if (k != i && norm(points[i] - points[k]) < distance_m) {
        alone[n] = false;
        break;
      }
  }
  return alone;
}

}  // namespace intent::tracking
