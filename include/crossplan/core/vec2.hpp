#pragma once
// Planar vectors. World frame: SUMO's net coordinates (metres, x east, y north, after the net's
// netOffset). Headings inside crossplan are mathematical: radians, counter-clockwise from +x.

#include <Eigen/Core>
#include <cmath>

namespace crossplan::core {

using Vec2 = Eigen::Vector2d;

// Unit vector of a mathematical heading (rad, CCW from +x).
inline Vec2 unit_from_heading(double heading_rad) {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}

// Mathematical heading (rad, CCW from +x) of a non-zero vector.
inline double heading_of(const Vec2& v) {
  return std::atan2(v.y(), v.x());
}

// z-component of the 2D cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0.0) {
    a += 2.0 * kPi;
  }
  return a - kPi;
}

}  // namespace crossplan::core
