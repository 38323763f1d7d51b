#pragma once
// Natural cubic spline of one variable: s(t) interpolates (knots[i], values[i]), is C² and has
// zero second derivative at both ends. Outside [knots.front(), knots.back()] it continues
// linearly (the end tangents), so evaluation never explodes.

#include <cstddef>
#include <vector>

namespace crossplan::geometry {

class CubicSpline {
 public:
  // knots strictly increasing, values.size() == knots.size() >= 2; else core::Error.
  CubicSpline(std::vector<double> knots, std::vector<double> values);

  double value(double t) const;
  double derivative(double t) const;
  double second_derivative(double t) const;

  const std::vector<double>& knots() const { return knots_; }
  const std::vector<double>& values() const { return values_; }

 private:
  // Index i of the interval [knots_[i], knots_[i+1]] containing t (clamped to the ends).
  std::size_t interval(double t) const;

  std::vector<double> knots_;
  std::vector<double> values_;
  std::vector<double> second_;  // s''(knots_[i]); 0 at both ends (natural)
};

}  // namespace crossplan::geometry
