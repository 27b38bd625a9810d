#pragma once
// Small geometric value types shared by every layer.
//
// Units: all lengths are metres, all angles radians, unless a name says otherwise.
// See docs/conventions.md for the coordinate conventions of the whole project.

#include <cmath>
#include <numbers>

namespace dc {

/// A point or vector in the world frame [m]. x points right, y points up (ROS map frame).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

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
  friend constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend constexpr Vec2 operator*(Vec2 a, double s) { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(Vec2 a, Vec2 b) = default;
};

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::hypot(a.x, a.y); }
constexpr double squaredNorm(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double distance(Vec2 a, Vec2 b) { return norm(b - a); }
/// Angle of a vector in (-pi, pi], measured counter-clockwise from +x. atan2(0, 0) = 0.
inline double angleOf(Vec2 a) { return std::atan2(a.y, a.x); }
/// Unit vector with the given heading [rad].
inline Vec2 unitVector(double heading) { return {std::cos(heading), std::sin(heading)}; }

/// Wraps an angle [rad] into [-pi, pi).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  a += std::numbers::pi;
  // Fast paths giving exactly what fmod gives: fmod(a, 2pi) is a itself for |a| < 2pi, and
  // a - 2pi for a in [2pi, 4pi), where the subtraction is exact (Sterbenz lemma).
  if (a >= kTwoPi && a < 2.0 * kTwoPi) {
    a -= kTwoPi;
  } else if (!(a > -kTwoPi && a < kTwoPi)) {
    a = std::fmod(a, kTwoPi);
  }
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

/// Integer cell coordinates: x = column counted from the left edge, y = row counted from the
/// bottom edge (so y grows upward like the world frame).
struct Cell {
  int x = 0;
  int y = 0;
  friend constexpr bool operator==(Cell a, Cell b) = default;
};

}  // namespace dc
