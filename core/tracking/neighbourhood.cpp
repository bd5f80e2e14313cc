#include "tracking/neighbourhood.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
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
  const auto key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
  };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  std::vector<std::size_t> off_grid;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (const auto c = cell(points[i])) cells[key(c->first, c->second)].push_back(i);
    else off_grid.push_back(i);
  }
  const auto close = [&](std::size_t i, std::size_t k) { return k != i && norm(points[i] - points[k]) < distance_m; };
  for (const std::size_t i : off_grid)  // rare: compared with everyone, as the all-pairs loop did
    for (std::size_t k = 0; k < points.size(); ++k)
      if (close(i, k)) alone[i] = alone[k] = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = cell(points[i]);
    if (!alone[i] || !c) continue;
    for (std::int64_t dx = -1; dx <= 1 && alone[i]; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && alone[i]; ++dy) {
        const auto it = cells.find(key(c->first + dx, c->second + dy));
        if (it == cells.end()) continue;
        for (const std::size_t k : it->second)
          if (close(i, k)) {
            alone[i] = false;
            break;
          }
      }
  }
  return alone;
}

}  // namespace intent::tracking
