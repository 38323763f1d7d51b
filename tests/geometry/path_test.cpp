#include "crossplan/geometry/path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crossplan/core/error.hpp"
#include "crossplan/core/rng.hpp"

namespace crossplan::geometry {
namespace {

using core::Vec2;
constexpr double kPi = std::numbers::pi;

// Points on a circle of radius r about c from angle a0 to a1 (rad), about spacing_m apart.
std::vector<Vec2> arc(const Vec2& c, double r, double a0, double a1, double spacing_m) {
  const int n = std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) * r / spacing_m)));
  std::vector<Vec2> points;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    points.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return points;
}

double polyline_distance(const std::vector<Vec2>& polyline, const Vec2& q) {
  double best = 1e300;
  for (size_t i = 1; i < polyline.size(); ++i) {
    const Vec2 ab = polyline[i] - polyline[i - 1];
    const double f = std::clamp((q - polyline[i - 1]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (polyline[i - 1] + f * ab - q).norm());
  }
  return best;
}

TEST(Path, StraightLine) {
  const Path path({{1.0, 2.0}, {1.0 + 30.0, 2.0 + 40.0}});
  EXPECT_NEAR(path.length(), 50.0, 1e-9);
  for (double p = 0.0; p <= 50.0; p += 0.37) {
    const Vec2 expected = Vec2(1.0, 2.0) + p * Vec2(0.6, 0.8);
    EXPECT_NEAR((path.position(p) - expected).norm(), 0.0, 1e-9) << p;
    EXPECT_NEAR((path.heading(p) - Vec2(0.6, 0.8)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(path.curvature(p), 0.0, 1e-9);
  }
  // Clamping.
  EXPECT_NEAR((path.position(-5.0) - Vec2(1.0, 2.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((path.position(80.0) - Vec2(31.0, 42.0)).norm(), 0.0, 1e-9);
  const Projection side =
      path.project(Vec2(1.0, 2.0) + 10.0 * Vec2(0.6, 0.8) + 3.0 * Vec2(-0.8, 0.6));
  EXPECT_NEAR(side.p_m, 10.0, 1e-6);
  EXPECT_NEAR(side.distance_m, 3.0, 1e-6);
  const Projection before = path.project({-10.0, 2.0});
  EXPECT_NEAR(before.p_m, 0.0, 1e-9);
}

TEST(Path, CircleArcLengthAndCurvature) {
  for (const double radius : {8.0, 15.0, 40.0}) {
    for (const double spacing : {0.5, 2.0}) {
      // Three quarters of a circle, counter-clockwise.
      const Path ccw(arc({5.0, -3.0}, radius, 0.0, 1.5 * kPi, spacing));
      EXPECT_NEAR(ccw.length(), 1.5 * kPi * radius, 1e-3 * 1.5 * kPi * radius) << radius;
      // Natural ends force κ = 0 at both ends; the interior is the circle's.
      for (double p = 0.2 * ccw.length(); p <= 0.8 * ccw.length(); p += 0.5) {
        EXPECT_NEAR(ccw.curvature(p), 1.0 / radius, 0.02 / radius) << radius << " " << p;
        const Vec2 radial = ccw.position(p) - Vec2(5.0, -3.0);
        EXPECT_NEAR(radial.norm(), radius, 0.01);
        EXPECT_NEAR(ccw.heading(p).dot(radial.normalized()), 0.0, 1e-3);
      }
      const Path cw(arc({0.0, 0.0}, radius, kPi, 0.0, spacing));
      EXPECT_LT(cw.curvature(0.5 * cw.length()), 0.0);
      EXPECT_NEAR(cw.curvature(0.5 * cw.length()), -1.0 / radius, 0.02 / radius);
    }
  }
}

TEST(Path, ParametrizedByArcLength) {
  std::vector<Vec2> polyline = arc({0.0, 0.0}, 12.0, -0.5 * kPi, 0.4 * kPi, 1.5);
  polyline.insert(polyline.begin(), Vec2(-40.0, -12.0));
  const Path path(polyline);
  // |dφ/dp| = 1: short chords equal their parameter step, and the heading is the derivative.
  const double dp = 1e-3;
  for (double p = 0.0; p + dp <= path.length(); p += 0.71) {
    const Vec2 chord = path.position(p + dp) - path.position(p);
    EXPECT_NEAR(chord.norm() / dp, 1.0, 1e-4) << p;
    EXPECT_NEAR((chord / dp - path.heading(p + 0.5 * dp)).norm(), 0.0, 2e-3) << p;
  }
  // The polyline points lie on the path.
  for (const Vec2& point : polyline) {
    EXPECT_LT(path.project(point).distance_m, 1e-3);
  }
}

TEST(Path, StraightRunInStaysStraightNextToCurve) {
  // A long straight lane (2 points, 100 m apart) followed by a tight turn: the spline must not
  // bulge off the straight lane.
  std::vector<Vec2> polyline{{-100.0, 0.0}, {0.0, 0.0}};
  const auto turn = arc({0.0, 10.0}, 10.0, -0.5 * kPi, 0.0, 1.0);
  polyline.insert(polyline.end(), turn.begin() + 1, turn.end());
  const Path path(polyline);
  for (double p = 0.0; p <= 95.0; p += 0.5) {
    EXPECT_LT(std::abs(path.position(p).y()), 0.01) << p;
  }
  for (double p = 0.0; p <= path.length(); p += 0.25) {
    EXPECT_LT(polyline_distance(polyline, path.position(p)), 0.05) << p;
  }
  const double sumo_length = 100.0 + 0.5 * kPi * 10.0;
  EXPECT_NEAR(path.length(), sumo_length, 1e-3 * sumo_length);
}

TEST(Path, ProjectionRoundTrip) {
  std::vector<Vec2> polyline{{-60.0, 5.0}, {-10.0, 5.0}};
  const auto bend = arc({-10.0, -10.0}, 15.0, 0.5 * kPi, -0.25 * kPi, 2.0);
  polyline.insert(polyline.end(), bend.begin() + 1, bend.end());
  const Path path(polyline);
  for (double p = 0.0; p <= path.length(); p += 0.113) {
    const Projection projection = path.project(path.position(p));
    EXPECT_NEAR(projection.p_m, p, 0.01) << p;
    EXPECT_LT(projection.distance_m, 1e-3);
    // Offsets along the normal (less than the radius) project back to the same p.
    const Vec2 t = path.heading(p);
    const Vec2 n(-t.y(), t.x());
    for (const double offset : {-3.0, -0.7, 1.2, 4.0}) {
      const Projection off = path.project(path.position(p) + offset * n);
      if (p > 0.5 && p < path.length() - 0.5) {
        EXPECT_NEAR(off.p_m, p, 0.01) << p << " " << offset;
        EXPECT_NEAR(off.distance_m, std::abs(offset), 0.01) << p << " " << offset;
      }
    }
  }
}

TEST(Path, ProjectionIsGlobalOnHairpin) {
  // A hairpin: two parallel legs 6 m apart; brute force over a dense sampling is the oracle.
  std::vector<Vec2> polyline{{0.0, 0.0}, {50.0, 0.0}};
  const auto turn = arc({50.0, 3.0}, 3.0, -0.5 * kPi, 0.5 * kPi, 0.5);
  polyline.insert(polyline.end(), turn.begin() + 1, turn.end());
  polyline.push_back({0.0, 6.0});
  const Path path(polyline);
  core::Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const Vec2 q(rng.uniform(-10.0, 65.0), rng.uniform(-10.0, 16.0));
    double best = 1e300;
    double best_p = 0.0;
    const int steps = static_cast<int>(std::ceil(path.length() / 0.01));
    for (int k = 0; k <= steps; ++k) {
      const double p = path.length() * k / steps;  // both ends included
      const double d = (path.position(p) - q).norm();
      if (d < best) {
        best = d;
        best_p = p;
      }
    }
    const Projection projection = path.project(q);
    // Never worse than the 1 cm brute force, and better by at most its half step.
    EXPECT_LE(projection.distance_m, best + 1e-6) << q.transpose();
    EXPECT_GE(projection.distance_m, best - 0.005) << q.transpose();
    EXPECT_NEAR((path.position(projection.p_m) - projection.point).norm(), 0.0, 1e-9);
    if (std::abs(projection.p_m - best_p) > 0.05) {
      // Only legitimate when two far-apart points are (almost) equally close.
      EXPECT_NEAR((path.position(best_p) - q).norm(), projection.distance_m, 5e-3);
    }
  }
}

TEST(Path, VertexArcLengths) {
  std::vector<Vec2> polyline{{-30.0, 0.0}, {0.0, 0.0}};
  const auto turn = arc({0.0, 12.0}, 12.0, -0.5 * kPi, 0.0, 2.0);
  polyline.insert(polyline.end(), turn.begin() + 1, turn.end());
  polyline.push_back({12.0, 40.0});
  const Path path(polyline);
  ASSERT_EQ(path.vertex_p_m().size(), polyline.size());
  EXPECT_EQ(path.vertex_p_m().front(), 0.0);
  EXPECT_NEAR(path.vertex_p_m().back(), path.length(), 1e-9);
  EXPECT_NEAR(path.vertex_p_m()[1], 30.0, 0.01);  // the straight run-in
  for (size_t i = 0; i < polyline.size(); ++i) {
    EXPECT_LT((path.position(path.vertex_p_m()[i]) - polyline[i]).norm(), 1e-3) << i;
  }
}

TEST(Path, CurvatureRobustToCentimetreWobble) {
  // The ring of the bundled roundabout as netconvert shapes it: ring lanes at r = 21.61 m whose
  // end points (shortened at the junction borders) sit at 21.505 m, joined by internal lanes at
  // 21.505..21.57 m. The kinks are centimetres, but a spline's second derivative sees them.
  const double deg = kPi / 180.0;
  std::vector<Vec2> polyline;
  auto add = [&](double angle_deg, double r) {
    polyline.push_back(r * Vec2(std::cos(angle_deg * deg), std::sin(angle_deg * deg)));
  };
  for (int quarter = 0; quarter < 3; ++quarter) {
    const double q = 90.0 * quarter;
    add(q - 17.8 + 0.0, 21.505);  // internal lane from the previous quarter
    add(q - 8.5, 21.535);
    add(q + 0.0, 21.57);
    add(q + 8.5, 21.535);
    add(q + 17.8, 21.505);  // ring lane
    add(q + 22.5, 21.615);
    add(q + 33.7, 21.608);
    add(q + 45.0, 21.609);
    add(q + 56.3, 21.608);
    add(q + 67.5, 21.615);
  }
  add(270.0 - 17.8, 21.505);
  const Path path(polyline);
  for (double p = 10.0; p <= path.length() - 10.0; p += 0.5) {
    EXPECT_NEAR(path.curvature(p), 1.0 / 21.6, 0.35 / 21.6) << p;
  }
}

TEST(Path, RejectsDegeneratePolylines) {
  EXPECT_THROW(Path({{1.0, 1.0}}), core::Error);
  EXPECT_THROW(Path({{1.0, 1.0}, {1.0, 1.0}}), core::Error);
  EXPECT_THROW(Path(std::vector<Vec2>{}), core::Error);
  EXPECT_THROW(Path({{0.0, 0.0}, {std::nan(""), 1.0}}), core::Error);
  // Duplicates are dropped, not fatal.
  const Path path({{0.0, 0.0}, {0.0, 0.0}, {3.0, 4.0}});
  EXPECT_EQ(path.polyline().size(), 2u);
  EXPECT_NEAR(path.length(), 5.0, 1e-9);
}

}  // namespace
}  // namespace crossplan::geometry
