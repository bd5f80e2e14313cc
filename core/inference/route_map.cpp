#include "inference/route_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace intent::inference {

namespace {

// Maps past this many counts (cells x headings x goals, 128 MB of doubles) are refused: a map that
// large is a mistake in its units (the JSON reader holds stored maps to the same bound).
constexpr std::size_t kMaxCounts = std::size_t{1} << 24;

// nx x ny cells of kHeadings x goals counts each, within kMaxCounts (checked without overflow).
bool fits(std::size_t nx, std::size_t ny, std::size_t goals) {
  const std::size_t per_cell = 8 * goals;
  return nx > 0 && ny > 0 && nx <= kMaxCounts / per_cell / ny;
}

// The grid covering [lo, hi] widened by margin on every side; throws when it would hold more
// than kMaxCounts counts (sizes compared as doubles first, so no cast overflows).
RouteMap::Grid gridOver(Vec2 lo, Vec2 hi, double margin, double cell, std::size_t goals, const char* what) {
  const double nx = std::ceil((hi.x - lo.x + 2.0 * margin) / cell) + 1.0;
  const double ny = std::ceil((hi.y - lo.y + 2.0 * margin) / cell) + 1.0;
  if (!(nx * ny * 8.0 * static_cast<double>(goals) <= static_cast<double>(kMaxCounts)))
    throw std::invalid_argument(std::string("RouteMap: ") + what + " span more than " + std::to_string(kMaxCounts) +
                                " counts (cells of " + std::to_string(cell) + " m x 8 headings x goals)");
  return {lo - Vec2{margin, margin}, static_cast<std::size_t>(nx), static_cast<std::size_t>(ny)};
}

void checkParams(const RouteMapParams& p) {
  if (!(p.cell_m > 0.0) || !std::isfinite(p.cell_m)) throw std::invalid_argument("RouteMap: cell_m must be > 0");
  if (!(p.smoothing_m >= 0.0) || !std::isfinite(p.smoothing_m))
    throw std::invalid_argument("RouteMap: smoothing_m must be >= 0");
  if (!(p.prior_tracks > 0.0) || !std::isfinite(p.prior_tracks))
    throw std::invalid_argument("RouteMap: prior_tracks must be > 0");
  if (!(p.max_goal_distance_m > 0.0)) throw std::invalid_argument("RouteMap: max_goal_distance_m must be > 0");
  if (!(p.min_step_m >= 0.0)) throw std::invalid_argument("RouteMap: min_step_m must be >= 0");
}

// The heading bin of a direction: 0 = +x, counter-clockwise in steps of 45°.
std::size_t headingBin(Vec2 d) {
  const long bin = std::lround(std::atan2(d.y, d.x) / (std::numbers::pi / 4.0));
  return static_cast<std::size_t>((bin % 8 + 8) % 8);
}

}  // namespace

RouteMap::RouteMap(std::span<const Goal> goals, std::span<const RouteTrack> tracks, const RouteMapParams& params)
    : params_(params) {
  if (goals.empty()) throw std::invalid_argument("RouteMap: no goals");
  checkParams(params);
  for (const Goal& g : goals) goal_ids_.push_back(g.id);
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -lo;
  for (const RouteTrack& t : tracks)
    for (const Vec2& p : t) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw std::invalid_argument("RouteMap: a non-finite position");
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
  if (!(lo.x <= hi.x)) return;  // no history: uniform everywhere
  grid_ = gridOver(lo, hi, params.smoothing_m, params.cell_m, goal_ids_.size(), "the tracks");
  tracks_.assign(grid_.nx * grid_.ny * kHeadings * goal_ids_.size(), 0.0);
  std::vector<std::size_t> touched;
  for (const RouteTrack& t : tracks) {
    if (t.size() < 2) continue;
    const std::size_t g = nearestGoal(goals, t.back(), params.max_goal_distance_m);
    if (g == goals.size()) continue;
    touched.clear();
    for (std::size_t i = 1; i < t.size(); ++i) {
      const Vec2 step = t[i] - t[i - 1];
      if (norm(step) >= params.min_step_m) entriesOf((t[i] + t[i - 1]) * 0.5, step, touched);
    }
    addTrack(touched, g);
  }
}

RouteMap RouteMap::overGoals(std::span<const Goal> goals, double margin_m, const RouteMapParams& params) {
  if (goals.empty()) throw std::invalid_argument("RouteMap: no goals");
  if (!(margin_m >= 0.0) || !std::isfinite(margin_m)) throw std::invalid_argument("RouteMap: margin must be >= 0");
  checkParams(params);
  Vec2 lo = goals[0].position, hi = lo;
  for (const Goal& g : goals) {
    lo = {std::min(lo.x, g.position.x), std::min(lo.y, g.position.y)};
    hi = {std::max(hi.x, g.position.x), std::max(hi.y, g.position.y)};
  }
  const Grid grid = gridOver(lo, hi, margin_m, params.cell_m, goals.size(), "the goals and margin");
  std::vector<int> ids;
  for (const Goal& g : goals) ids.push_back(g.id);
  return RouteMap(std::move(ids), grid, params, {});
}

void RouteMap::entriesOf(Vec2 p, Vec2 step, std::vector<std::size_t>& out) const {
  if (tracks_.empty()) return;
  const auto reach = static_cast<long>(std::ceil(params_.smoothing_m / params_.cell_m));
  const std::size_t heading = headingBin(step);
  const long cx = std::lround((p.x - grid_.origin.x) / params_.cell_m);
  const long cy = std::lround((p.y - grid_.origin.y) / params_.cell_m);
  for (long y = std::max(cy - reach, 0L); y <= std::min(cy + reach, static_cast<long>(grid_.ny) - 1); ++y)
    for (long x = std::max(cx - reach, 0L); x <= std::min(cx + reach, static_cast<long>(grid_.nx) - 1); ++x)
      for (std::size_t h : {heading + kHeadings - 1, heading, heading + 1})
        out.push_back(index(static_cast<std::size_t>(x), static_cast<std::size_t>(y), h % kHeadings));
}

void RouteMap::addTrack(std::vector<std::size_t>& entries, std::size_t goal) {
  if (entries.empty() || goal >= goal_ids_.size()) return;
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  for (std::size_t i : entries) tracks_[i + goal] += 1.0;
  ++tracks_counted_;
}

RouteMap::RouteMap(std::vector<int> goal_ids, Grid grid, const RouteMapParams& params, std::span<const Count> counts)
    : goal_ids_(std::move(goal_ids)), grid_(grid), params_(params) {
  if (goal_ids_.empty()) throw std::invalid_argument("RouteMap: no goals");
  checkParams(params);
  if (!std::isfinite(grid.origin.x) || !std::isfinite(grid.origin.y))
    throw std::invalid_argument("RouteMap: the grid's origin is not finite");
  if (grid.nx == 0 || grid.ny == 0) {
    if (!counts.empty()) throw std::invalid_argument("RouteMap: counts on an empty grid");
    grid_ = {};
    return;
  }
  if (!fits(grid.nx, grid.ny, goal_ids_.size()))
    throw std::invalid_argument("RouteMap: a grid of more than " + std::to_string(kMaxCounts) +
                                " counts (cells x 8 headings x goals)");
  tracks_.assign(grid_.nx * grid_.ny * kHeadings * goal_ids_.size(), 0.0);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const Count& c = counts[i];
    const std::string where = "RouteMap: count " + std::to_string(i);
    if (c.x >= grid_.nx || c.y >= grid_.ny) throw std::invalid_argument(where + " is outside the grid");
    if (c.heading >= kHeadings) throw std::invalid_argument(where + ": heading must be 0..7");
    if (c.goal >= goal_ids_.size()) throw std::invalid_argument(where + ": goal index out of range");
    if (!(c.tracks >= 0.0) || !std::isfinite(c.tracks))
      throw std::invalid_argument(where + ": tracks must be finite and >= 0");
    tracks_[index(c.x, c.y, c.heading) + c.goal] = c.tracks;
  }
}

std::vector<RouteMap::Count> RouteMap::counts() const {
  std::vector<Count> out;
  const std::size_t n = goal_ids_.size();
  for (std::size_t y = 0; y < grid_.ny; ++y)
    for (std::size_t x = 0; x < grid_.nx; ++x)
      for (std::size_t h = 0; h < kHeadings; ++h)
        for (std::size_t g = 0; g < n; ++g)
          if (const double c = tracks_[index(x, y, h) + g]; c != 0.0) out.push_back({x, y, h, g, c});
  return out;
}

void RouteMap::logShare(Vec2 p, Vec2 velocity, std::vector<double>& out) const {
  const std::size_t n = goal_ids_.size();
  out.assign(n, -std::log(static_cast<double>(n)));
  if (tracks_.empty() || norm(velocity) < 0.2) return;
  const long cx = std::lround((p.x - grid_.origin.x) / params_.cell_m);
  const long cy = std::lround((p.y - grid_.origin.y) / params_.cell_m);
  if (cx < 0 || cy < 0 || cx >= static_cast<long>(grid_.nx) || cy >= static_cast<long>(grid_.ny)) return;
  const double* c = &tracks_[index(static_cast<std::size_t>(cx), static_cast<std::size_t>(cy), headingBin(velocity))];
  double total = 0.0;
  for (std::size_t g = 0; g < n; ++g) total += c[g];
  const double a = params_.prior_tracks;
  for (std::size_t g = 0; g < n; ++g) out[g] = std::log((c[g] + a / static_cast<double>(n)) / (total + a));
}

}  // namespace intent::inference
