#include "crossplan/geometry/spline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "crossplan/core/error.hpp"

namespace crossplan::geometry {

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<double> values)
    : knots_(std::move(knots)), values_(std::move(values)) {
  const size_t n = knots_.size();
  if (n < 2 || values_.size() != n) {
    throw core::Error("CubicSpline: needs >= 2 knots and as many values (got " + std::to_string(n) +
                      " knots, " + std::to_string(values_.size()) + " values)");
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    if (!(knots_[i + 1] > knots_[i]) || !std::isfinite(knots_[i + 1] - knots_[i])) {
      throw core::Error("CubicSpline: knots must be finite and strictly increasing (knot " +
                        std::to_string(i + 1) + ")");
    }
  }
  // Natural spline: solve the tridiagonal system for the interior second derivatives M_i:
  // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}), M_0 = M_{n-1} = 0.
  second_.assign(n, 0.0);
  if (n == 2) {
    return;
  }
  const size_t m = n - 2;
  std::vector<double> diag(m);
  std::vector<double> upper(m);
  std::vector<double> rhs(m);
  for (size_t k = 0; k < m; ++k) {
    const size_t i = k + 1;
    const double h0 = knots_[i] - knots_[i - 1];
    const double h1 = knots_[i + 1] - knots_[i];
    diag[k] = 2.0 * (h0 + h1);
    upper[k] = h1;
    rhs[k] = 6.0 * ((values_[i + 1] - values_[i]) / h1 - (values_[i] - values_[i - 1]) / h0);
  }
  // Thomas algorithm (the matrix is strictly diagonally dominant, so no pivoting is needed).
  for (size_t k = 1; k < m; ++k) {
    const double lower = knots_[k + 1] - knots_[k];  // h_{i-1} for row i = k + 1
    const double w = lower / diag[k - 1];
    diag[k] -= w * upper[k - 1];
    rhs[k] -= w * rhs[k - 1];
  }
  second_[m] = rhs[m - 1] / diag[m - 1];
  for (size_t k = m - 1; k-- > 0;) {
    second_[k + 1] = (rhs[k] - upper[k] * second_[k + 2]) / diag[k];
  }
}

size_t CubicSpline::interval(double t) const {
  if (t <= knots_.front()) {
    return 0;
  }
  if (t >= knots_.back()) {
    return knots_.size() - 2;
  }
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  return static_cast<size_t>(it - knots_.begin()) - 1;
}

double CubicSpline::value(double t) const {
  if (t < knots_.front()) {
    return values_.front() + derivative(knots_.front()) * (t - knots_.front());
  }
  if (t > knots_.back()) {
    return values_.back() + derivative(knots_.back()) * (t - knots_.back());
  }
  const size_t i = interval(t);
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - t) / h;
  const double b = (t - knots_[i]) / h;
  return a * values_[i] + b * values_[i + 1] +
         ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[i + 1]) * h * h / 6.0;
}

double CubicSpline::derivative(double t) const {
  const double tc = std::clamp(t, knots_.front(), knots_.back());
  const size_t i = interval(tc);
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - tc) / h;
  const double b = (tc - knots_[i]) / h;
  return (values_[i + 1] - values_[i]) / h +
         (-(3.0 * a * a - 1.0) * second_[i] + (3.0 * b * b - 1.0) * second_[i + 1]) * h / 6.0;
}

double CubicSpline::second_derivative(double t) const {
  if (t < knots_.front() || t > knots_.back()) {
    return 0.0;  // linear continuation
  }
  const size_t i = interval(t);
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - t) / h;
  const double b = (t - knots_[i]) / h;
  return a * second_[i] + b * second_[i + 1];
}

}  // namespace crossplan::geometry
