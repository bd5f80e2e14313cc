#include "motion/velocity_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intent::motion {

namespace {

// Candidates are keyed by the legs they lie on (leg L = side L%2 of obstacle L/2, stored +1 so
// that 0 means "none") and a kind: 0 crossing, 1 projection, 2 and 3 the near and far circle
// crossing.
constexpr std::uint64_t candidateKey(std::uint32_t leg_a, std::uint32_t leg_b, std::uint32_t kind) {
  return (static_cast<std::uint64_t>(leg_a + 1) << 33) | (static_cast<std::uint64_t>(leg_b + 1) << 2) | kind;
}

Vec2 legDirection(const VelocityObstacle& vo, std::uint32_t leg) { return (leg & 1u) == 0 ? vo.side1 : vo.side2; }

// Branch-free over all obstacles (the same test as contains()): with a handful of obstacles,
// scanning them all beats mispredicting an early exit.
bool isValid(std::span<const VelocityObstacle> obstacles, const VelocityCandidate& c) {
  bool blocked = false;
  const auto n = static_cast<std::uint32_t>(obstacles.size());
  for (std::uint32_t m = 0; m < n; ++m) {
    const Vec2 w = c.velocity - obstacles[m].apex;
    const bool inside = (det(obstacles[m].side1, w) > 0.0) & (det(obstacles[m].side2, w) < 0.0);
    blocked |= inside & (m != c.obstacle_a) & (m != c.obstacle_b);
  }
  return !blocked;
}

// The deepest penetration into any obstacle but the candidate's own; stops early (returning a
// value above `enough`) once it exceeds `enough`, since the caller then discards it anyway.
double worstPenetration(std::span<const VelocityObstacle> obstacles, const VelocityCandidate& c, double enough) {
  double worst = 0.0;
  for (std::uint32_t m = 0; m < obstacles.size(); ++m) {
    if (m == c.obstacle_a || m == c.obstacle_b) continue;
    worst = std::max(worst, penetration(obstacles[m], c.velocity));
    if (worst > enough) return worst;
  }
  return worst;
}

VelocityCandidate preferredCandidate(Vec2 preferred, double max_speed) {
  return {clampedLength(preferred, max_speed), kNoObstacle, kNoObstacle, 0};
}

// (b) projection of the preferred velocity on leg `leg`.
template <class Emit>
void projectionCandidate(const VelocityObstacle& vo, std::uint32_t leg, Vec2 preferred, double max_speed_sq,
                         Emit&& emit) {
  const Vec2 dir = legDirection(vo, leg);
  const double t = dot(preferred - vo.apex, dir);
  if (!(t > 0.0)) return;
  const Vec2 v = vo.apex + t * dir;
  if (normSq(v) < max_speed_sq) emit(VelocityCandidate{v, leg / 2, leg / 2, candidateKey(leg, leg, 1)});
}

// (c) where leg `leg` crosses the max-speed circle.
template <class Emit>
void circleCandidates(const VelocityObstacle& vo, std::uint32_t leg, double max_speed_sq, Emit&& emit) {
  const Vec2 dir = legDirection(vo, leg);
  const double b = dot(vo.apex, dir);
  const double disc = b * b - (normSq(vo.apex) - max_speed_sq);
  if (!(disc > 0.0)) return;
  const double root = std::sqrt(disc);
  const double t_near = -b - root;
  const double t_far = -b + root;
  if (t_near >= 0.0) emit(VelocityCandidate{vo.apex + t_near * dir, leg / 2, leg / 2, candidateKey(leg, leg, 2)});
  if (t_far >= 0.0) emit(VelocityCandidate{vo.apex + t_far * dir, leg / 2, leg / 2, candidateKey(leg, leg, 3)});
}

// Crossings of ray (a, da) with n rays (b[i], db[i]): where they cross at parameters >= 0
// strictly inside the max-speed disc, out_x/out_y get the point and out_d2 its squared distance
// from `preferred`; elsewhere out_d2 is infinity. Straight-line arithmetic with no branches, so
// the loop vectorises; the one-pair case goes through the same code, so the exhaustive search
// sees bitwise the same points.
void crossRays(double ax, double ay, double dax, double day, const double* __restrict bx, const double* __restrict by,
               const double* __restrict dbx, const double* __restrict dby, std::size_t n, double max_speed_sq,
               Vec2 preferred, double* __restrict out_x, double* __restrict out_y, double* __restrict out_d2) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double denom = dax * dby[i] - day * dbx[i];
    const double ox = ax - bx[i];
    const double oy = ay - by[i];
    const double s_num = dbx[i] * oy - dby[i] * ox;
    const double t_num = dax * oy - day * ox;
    const double divisor = denom != 0.0 ? denom : 1.0;  // parallel legs never cross
    const double s = s_num / divisor;
    const double t = t_num / divisor;
    const double x = ax + s * dax;
    const double y = ay + s * day;
    const double ex = x - preferred.x;
    const double ey = y - preferred.y;
    const bool inside = (denom != 0.0) & (s >= 0.0) & (t >= 0.0) & (x * x + y * y < max_speed_sq);
    out_x[i] = x;
    out_y[i] = y;
    out_d2[i] = inside ? ex * ex + ey * ey : kNone;
  }
}

// (d) crossing of legs a < b.
template <class Emit>
void crossingCandidate(std::span<const VelocityObstacle> obstacles, std::uint32_t a, std::uint32_t b, Vec2 preferred,
                       double max_speed_sq, Emit&& emit) {
  const VelocityObstacle& va = obstacles[a / 2];
  const VelocityObstacle& vb = obstacles[b / 2];
  if (a / 2 == b / 2) {  // an obstacle's own legs meet at its apex
    if (normSq(va.apex) < max_speed_sq) emit(VelocityCandidate{va.apex, a / 2, a / 2, candidateKey(a, b, 0)});
    return;
  }
  const Vec2 da = legDirection(va, a);
  const Vec2 db = legDirection(vb, b);
  double x, y, d2;
  crossRays(va.apex.x, va.apex.y, da.x, da.y, &vb.apex.x, &vb.apex.y, &db.x, &db.y, 1, max_speed_sq, preferred, &x, &y,
            &d2);
  if (d2 != std::numeric_limits<double>::infinity())
    emit(VelocityCandidate{{x, y}, a / 2, b / 2, candidateKey(a, b, 0)});
}

// Square of a distance lower bound, lowered by slack (m/s) to absorb rounding.
double safeBoundSq(double distance, double slack) {
  const double lowered = distance - slack;
  return lowered > 0.0 ? lowered * lowered : 0.0;
}

struct Best {
  bool found = false;
  double distance_sq = std::numeric_limits<double>::infinity();
  std::uint64_t key = 0;
  Vec2 velocity;

  bool beats(double d2, std::uint64_t k) const { return !found || d2 < distance_sq || (d2 == distance_sq && k < key); }
};

SelectionResult leastPenetration(std::span<const VelocityObstacle> obstacles, Vec2 preferred,
                                 const std::vector<VelocityCandidate>& candidates) {
  double best_worst = std::numeric_limits<double>::infinity();
  double best_d2 = best_worst;
  std::uint64_t best_key = 0;
  Vec2 best_v = candidates.front().velocity;
  for (const VelocityCandidate& c : candidates) {
    const double worst = worstPenetration(obstacles, c, best_worst);
    const double d2 = normSq(c.velocity - preferred);
    if (worst < best_worst || (worst == best_worst && (d2 < best_d2 || (d2 == best_d2 && c.key < best_key)))) {
      best_worst = worst;
      best_d2 = d2;
      best_key = c.key;
      best_v = c.velocity;
    }
  }
  return {best_v, false};
}

}  // namespace

namespace {

// Calls emit for every candidate (a)-(d), in key order.
template <class Emit>
void forEachCandidate(std::span<const VelocityObstacle> obstacles, Vec2 preferred, double max_speed_mps, Emit&& emit) {
  const double max_speed_sq = max_speed_mps * max_speed_mps;
  emit(preferredCandidate(preferred, max_speed_mps));
  const auto legs = static_cast<std::uint32_t>(2 * obstacles.size());
  for (std::uint32_t leg = 0; leg < legs; ++leg) {
    projectionCandidate(obstacles[leg / 2], leg, preferred, max_speed_sq, emit);
    circleCandidates(obstacles[leg / 2], leg, max_speed_sq, emit);
  }
  for (std::uint32_t a = 0; a < legs; ++a)
    for (std::uint32_t b = a + 1; b < legs; ++b) crossingCandidate(obstacles, a, b, preferred, max_speed_sq, emit);
}

}  // namespace

void enumerateCandidates(std::span<const VelocityObstacle> obstacles, Vec2 preferred, double max_speed_mps,
                         std::vector<VelocityCandidate>& out) {
  out.clear();
  forEachCandidate(obstacles, preferred, max_speed_mps, [&](const VelocityCandidate& c) { out.push_back(c); });
}

SelectionResult selectVelocityExhaustive(std::span<const VelocityObstacle> obstacles, Vec2 preferred,
                                         double max_speed_mps, SelectionScratch& scratch) {
  // As public HRVO implementations do it: every candidate built and stored, ordered by
  // distance, tested in that order until one is valid.
  auto& all = scratch.candidates;
  enumerateCandidates(obstacles, preferred, max_speed_mps, all);
  auto& order = scratch.order;
  order.clear();
  for (std::uint32_t i = 0; i < all.size(); ++i) order.push_back({normSq(all[i].velocity - preferred), all[i].key, i});
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
    return x.distance_sq < y.distance_sq || (x.distance_sq == y.distance_sq && x.key < y.key);
  });
  for (const auto& o : order)
    if (isValid(obstacles, all[o.slot])) return {all[o.slot].velocity, true};
  return leastPenetration(obstacles, preferred, all);
}

SelectionResult selectVelocity(std::span<const VelocityObstacle> obstacles, Vec2 preferred, double max_speed_mps,
                               SelectionScratch& scratch) {
  const VelocityCandidate first = preferredCandidate(preferred, max_speed_mps);
  if (isValid(obstacles, first)) return {first.velocity, true};

  // The answer is the minimum of (distance, key) over valid candidates, whatever order they
  // are visited in. A candidate on a leg is no nearer than the leg's line, so once a valid
  // candidate is known, legs (and pairs of legs) whose line is farther are skipped without
  // building their candidates. Bounds are lowered by far more than rounding error, so a
  // candidate that could tie or win is never skipped.
  const double slack = 1e-12 * (1.0 + max_speed_mps + norm(preferred));
  const double max_speed_sq = max_speed_mps * max_speed_mps;
  SelectionScratch::Legs& legs = scratch.legs;
  const auto leg_count = static_cast<std::uint32_t>(2 * obstacles.size());
  legs.resize(leg_count);
  for (std::uint32_t leg = 0; leg < leg_count; ++leg) {
    const VelocityObstacle& vo = obstacles[leg / 2];
    const Vec2 dir = legDirection(vo, leg);
    legs.apex_x[leg] = vo.apex.x;
    legs.apex_y[leg] = vo.apex.y;
    legs.dir_x[leg] = dir.x;
    legs.dir_y[leg] = dir.y;
    legs.bound_sq[leg] = safeBoundSq(std::abs(det(dir, preferred - vo.apex)), slack);
  }

  Best best;
  const auto consider = [&](const VelocityCandidate& c) {
    const double d2 = normSq(c.velocity - preferred);
    if (best.beats(d2, c.key) && isValid(obstacles, c)) best = {true, d2, c.key, c.velocity};
  };
  const auto hopeless = [&](double bound_sq) { return best.found && bound_sq > best.distance_sq; };
  for (std::uint32_t leg = 0; leg < leg_count; ++leg) {
    if (hopeless(legs.bound_sq[leg])) continue;
    projectionCandidate(obstacles[leg / 2], leg, preferred, max_speed_sq, consider);
    circleCandidates(obstacles[leg / 2], leg, max_speed_sq, consider);
  }
  // Crossings, a row at a time: the arithmetic for the whole row first (vectorised), then
  // validity only for those nearer than the best so far.
  auto& row = scratch.row;
  row.resize(leg_count);
  for (std::uint32_t a = 0; a < leg_count; ++a) {
    if (hopeless(legs.bound_sq[a])) continue;
    const double ax = legs.apex_x[a], ay = legs.apex_y[a];
    const double dax = legs.dir_x[a], day = legs.dir_y[a];
    const std::size_t n = leg_count - (a + 1);
    crossRays(ax, ay, dax, day, &legs.apex_x[a + 1], &legs.apex_y[a + 1], &legs.dir_x[a + 1], &legs.dir_y[a + 1], n,
              max_speed_sq, preferred, &row.x[a + 1], &row.y[a + 1], &row.distance_sq[a + 1]);
    const std::uint32_t first = a + 1;
    if ((a & 1u) == 0 && first < leg_count) {
      crossingCandidate(obstacles, a, first, preferred, max_speed_sq, consider);  // the apex
    } else if (first < leg_count) {
      const double d2 = row.distance_sq[first];
      if (d2 != std::numeric_limits<double>::infinity() && !hopeless(legs.bound_sq[first]) &&
          best.beats(d2, candidateKey(a, first, 0)))
        consider(VelocityCandidate{{row.x[first], row.y[first]}, a / 2, first / 2, candidateKey(a, first, 0)});
    }
    for (std::uint32_t b = a + 2; b < leg_count; ++b) {
      const double d2 = row.distance_sq[b];
      if (d2 == std::numeric_limits<double>::infinity() || hopeless(legs.bound_sq[b]) ||
          !best.beats(d2, candidateKey(a, b, 0)))
        continue;
      consider(VelocityCandidate{{row.x[b], row.y[b]}, a / 2, b / 2, candidateKey(a, b, 0)});
    }
  }
  if (best.found) return {best.velocity, true};

  // No valid candidate anywhere: boxed in.
  enumerateCandidates(obstacles, preferred, max_speed_mps, scratch.candidates);
  return leastPenetration(obstacles, preferred, scratch.candidates);
}

void SharedSelection::prepare(std::span<const VelocityObstacle> obstacles, double max_speed_mps) {
  obstacles_ = obstacles;
  max_speed_mps_ = max_speed_mps;
  const double max_speed_sq = max_speed_mps * max_speed_mps;
  // Validity does not depend on the preferred velocity either, so only the valid ones are kept.
  fixed_.clear();
  const auto keep_if_valid = [&](const VelocityCandidate& c) {
    if (isValid(obstacles_, c)) fixed_.push_back(c);
  };
  const auto leg_count = static_cast<std::uint32_t>(2 * obstacles.size());
  for (std::uint32_t leg = 0; leg < leg_count; ++leg)
    circleCandidates(obstacles[leg / 2], leg, max_speed_sq, keep_if_valid);
  SelectionScratch::Legs& legs = scratch_.legs;
  legs.resize(leg_count);
  for (std::uint32_t leg = 0; leg < leg_count; ++leg) {
    const Vec2 dir = legDirection(obstacles[leg / 2], leg);
    legs.apex_x[leg] = obstacles[leg / 2].apex.x;
    legs.apex_y[leg] = obstacles[leg / 2].apex.y;
    legs.dir_x[leg] = dir.x;
    legs.dir_y[leg] = dir.y;
  }
  auto& row = scratch_.row;
  row.resize(leg_count);
  for (std::uint32_t a = 0; a < leg_count; ++a) {
    // The same row arithmetic as selectVelocity, so the points are bitwise the same.
    crossRays(legs.apex_x[a], legs.apex_y[a], legs.dir_x[a], legs.dir_y[a], &legs.apex_x[a + 1], &legs.apex_y[a + 1],
              &legs.dir_x[a + 1], &legs.dir_y[a + 1], leg_count - (a + 1), max_speed_sq, Vec2{}, &row.x[a + 1],
              &row.y[a + 1], &row.distance_sq[a + 1]);
    for (std::uint32_t b = a + 1; b < leg_count; ++b) {
      if ((a & 1u) == 0 && b == a + 1) {
        crossingCandidate(obstacles, a, b, Vec2{}, max_speed_sq, keep_if_valid);  // the apex
      } else if (row.distance_sq[b] != std::numeric_limits<double>::infinity()) {
        keep_if_valid(VelocityCandidate{{row.x[b], row.y[b]}, a / 2, b / 2, candidateKey(a, b, 0)});
      }
    }
  }
}

SelectionResult SharedSelection::select(Vec2 preferred) {
  const VelocityCandidate first = preferredCandidate(preferred, max_speed_mps_);
  if (isValid(obstacles_, first)) return {first.velocity, true};
  const double max_speed_sq = max_speed_mps_ * max_speed_mps_;
  Best best;
  for (const VelocityCandidate& c : fixed_) {
    const double d2 = normSq(c.velocity - preferred);
    if (best.beats(d2, c.key)) best = {true, d2, c.key, c.velocity};
  }
  const auto legs = static_cast<std::uint32_t>(2 * obstacles_.size());
  for (std::uint32_t leg = 0; leg < legs; ++leg)
    projectionCandidate(obstacles_[leg / 2], leg, preferred, max_speed_sq, [&](const VelocityCandidate& c) {
      const double d2 = normSq(c.velocity - preferred);
      if (best.beats(d2, c.key) && isValid(obstacles_, c)) best = {true, d2, c.key, c.velocity};
    });
  if (best.found) return {best.velocity, true};
  enumerateCandidates(obstacles_, preferred, max_speed_mps_, all_);
  return leastPenetration(obstacles_, preferred, all_);
}

}  // namespace intent::motion
