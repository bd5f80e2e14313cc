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
  std::sort(sorted.begin(), sorted.end(), [](const Entry& a, const Entry& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.index < b.index;
  });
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

}  // namespace intent::tracking
