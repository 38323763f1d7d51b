#include "crossplan/geometry/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"

namespace crossplan::geometry {
namespace {

TEST(CubicSpline, InterpolatesKnots) {
  core::Rng rng(7);
  std::vector<double> knots{0.0};
  std::vector<double> values{rng.normal()};
  for (int i = 0; i < 20; ++i) {
    knots.push_back(knots.back() + rng.uniform(0.1, 3.0));
    values.push_back(rng.normal());
  }
  const CubicSpline spline(knots, values);
  for (size_t i = 0; i < knots.size(); ++i) {
    EXPECT_NEAR(spline.value(knots[i]), values[i], 1e-12);
  }
}

TEST(CubicSpline, ThreeKnotClosedForm) {
  // Knots 0, 1, 2, values 0, 1, 0: M1 = -3 (4 M1 = 6 (-1 - 1)), so on [0, 1]
  // s(t) = t - (t³ - t) / 2 ... i.e. s(t) = t + (t³ - t)(-3)/6.
  const CubicSpline spline({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  for (double t = 0.0; t <= 1.0; t += 0.125) {
    const double expected = t - 0.5 * (t * t * t - t);
    EXPECT_NEAR(spline.value(t), expected, 1e-14) << t;
    EXPECT_NEAR(spline.derivative(t), 1.0 - 0.5 * (3.0 * t * t - 1.0), 1e-14) << t;
    EXPECT_NEAR(spline.second_derivative(t), -3.0 * t, 1e-14) << t;
    // Symmetric about t = 1.
    EXPECT_NEAR(spline.value(2.0 - t), expected, 1e-14) << t;
  }
}

TEST(CubicSpline, NaturalEndsAndSmoothness) {
  core::Rng rng(11);
  std::vector<double> knots{0.0};
  std::vector<double> values{0.0};
  for (int i = 0; i < 15; ++i) {
    knots.push_back(knots.back() + rng.uniform(0.2, 2.0));
    values.push_back(rng.uniform(-5.0, 5.0));
  }
  const CubicSpline spline(knots, values);
  EXPECT_NEAR(spline.second_derivative(knots.front()), 0.0, 1e-12);
  EXPECT_NEAR(spline.second_derivative(knots.back()), 0.0, 1e-12);
  // C¹ and C² at the interior knots (left and right limits agree).
  for (size_t i = 1; i + 1 < knots.size(); ++i) {
    const double e = 1e-9;
    EXPECT_NEAR(spline.derivative(knots[i] - e), spline.derivative(knots[i] + e), 1e-6);
    EXPECT_NEAR(spline.second_derivative(knots[i] - e), spline.second_derivative(knots[i] + e),
                1e-6);
  }
}

TEST(CubicSpline, ReproducesLinearExactly) {
  const std::vector<double> knots{-2.0, -0.5, 0.25, 1.0, 4.0, 4.5};
  std::vector<double> values;
  for (double t : knots) {
    values.push_back(3.0 * t - 1.5);
  }
  const CubicSpline spline(knots, values);
  for (double t = -2.0; t <= 4.5; t += 0.01) {
    EXPECT_NEAR(spline.value(t), 3.0 * t - 1.5, 1e-12);
    EXPECT_NEAR(spline.derivative(t), 3.0, 1e-12);
    EXPECT_NEAR(spline.second_derivative(t), 0.0, 1e-12);
  }
  // Linear continuation outside the knots.
  EXPECT_NEAR(spline.value(6.0), 3.0 * 6.0 - 1.5, 1e-12);
  EXPECT_NEAR(spline.value(-3.0), 3.0 * -3.0 - 1.5, 1e-12);
}

TEST(CubicSpline, ConvergesToSmoothFunction) {
  // Interior error of the natural spline of sin on h = 0.05 is O(h⁴) away from the ends.
  std::vector<double> knots;
  std::vector<double> values;
  for (int i = 0; i <= 200; ++i) {
    knots.push_back(0.05 * i);
    values.push_back(std::sin(knots.back()));
  }
  const CubicSpline spline(knots, values);
  for (double t = 2.0; t <= 8.0; t += 0.013) {
    EXPECT_NEAR(spline.value(t), std::sin(t), 1e-6);
    EXPECT_NEAR(spline.derivative(t), std::cos(t), 1e-4);
    EXPECT_NEAR(spline.second_derivative(t), -std::sin(t), 1e-2);
  }
}

TEST(CubicSpline, RejectsBadKnots) {
  EXPECT_THROW(CubicSpline({0.0}, {1.0}), core::Error);
  EXPECT_THROW(CubicSpline({0.0, 1.0}, {1.0}), core::Error);
  EXPECT_THROW(CubicSpline({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), core::Error);
  EXPECT_THROW(CubicSpline({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}), core::Error);
}

}  // namespace
}  // namespace crossplan::geometry
