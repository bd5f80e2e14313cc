#pragma once
// A 2-D vector of doubles: positions in metres, velocities in m/s, on the ground plane.
// Plain value type; every operation is inline so the hot loops of the motion model compile to
// straight-line arithmetic.

#include <cmath>

namespace intent {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// z component of the 3-D cross product: > 0 when b lies counter-clockwise of a.
constexpr double det(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
constexpr double normSq(Vec2 a) { return dot(a, a); }
inline double norm(Vec2 a) { return std::sqrt(normSq(a)); }
// Rotated by +90 degrees (counter-clockwise).
constexpr Vec2 perpLeft(Vec2 a) { return {-a.y, a.x}; }
// Rotated by -90 degrees (clockwise).
constexpr Vec2 perpRight(Vec2 a) { return {a.y, -a.x}; }

// Unit vector along a; the zero vector stays zero (callers that need a direction check first).
inline Vec2 normalized(Vec2 a) {
  const double n = norm(a);
  return n > 0.0 ? a / n : Vec2{};
}

// a shortened to at most max_length, direction kept.
inline Vec2 clampedLength(Vec2 a, double max_length) {
  const double n2 = normSq(a);
  if (n2 <= max_length * max_length) return a;
  return a * (max_length / std::sqrt(n2));
}

}  // namespace intent
