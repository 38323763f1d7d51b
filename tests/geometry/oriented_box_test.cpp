#include "crossplan/geometry/oriented_box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crossplan/core/rng.hpp"

namespace crossplan::geometry {
namespace {

using core::Vec2;
using Quad = std::array<Vec2, 4>;

// --- brute-force oracle: convex polygons intersect iff an edge pair intersects or one polygon
// contains a vertex of the other (closed sets, so touching counts).
int orientation_sign(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = core::cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation_sign(a, b, c);
  const int o2 = orientation_sign(a, b, d);
  const int o3 = orientation_sign(c, d, a);
  const int o4 = orientation_sign(c, d, b);
  if (o1 != o2 && o3 != o4) {
    return true;
  }
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

bool inside(const Quad& quad, const Vec2& p) {  // quad counter-clockwise, closed
  for (size_t i = 0; i < 4; ++i) {
    if (core::cross(quad[(i + 1) % 4] - quad[i], p - quad[i]) < 0.0) {
      return false;
    }
  }
  return true;
}

bool brute_overlap(const Quad& a, const Quad& b) {
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      if (segments_intersect(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4])) {
        return true;
      }
    }
  }
  return inside(a, b[0]) || inside(b, a[0]);
}

// Distance from a point to a filled box, in closed form (box frame, clamp to the extents).
double point_box_distance(const Vec2& p, const OrientedBox& box) {
  const Vec2 u = core::unit_from_heading(box.heading_rad);
  const Vec2 d = p - box.centre;
  const double along = std::max(0.0, std::abs(d.dot(u)) - 0.5 * box.length_m);
  const double across = std::max(0.0, std::abs(core::cross(u, d)) - 0.5 * box.width_m);
  return std::hypot(along, across);
}

// Sampled distance: boundary points of each box against the other (filled) box. An upper bound
// on the true distance, within one sampling step of it.
double sampled_distance(const OrientedBox& a, const OrientedBox& b, int per_edge) {
  double best = 1e300;
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    const Quad c = corners(*from);
    for (size_t i = 0; i < 4; ++i) {
      for (int s = 0; s <= per_edge; ++s) {
        const Vec2 p = c[i] + (c[(i + 1) % 4] - c[i]) * (static_cast<double>(s) / per_edge);
        best = std::min(best, point_box_distance(p, *to));
      }
    }
  }
  return best;
}

OrientedBox random_box(core::Rng& rng, double spread) {
  return OrientedBox{Vec2(rng.uniform(-spread, spread), rng.uniform(-spread, spread)),
                     rng.uniform(-std::numbers::pi, std::numbers::pi), rng.uniform(0.5, 6.0),
                     rng.uniform(0.3, 2.5)};
}

TEST(OrientedBox, CornersCounterClockwise) {
  const OrientedBox box{{1.0, 2.0}, 0.5 * std::numbers::pi, 4.0, 2.0};
  const Quad c = corners(box);
  EXPECT_NEAR((c[0] - Vec2(2.0, 4.0)).norm(), 0.0, 1e-12);  // front-right
  EXPECT_NEAR((c[1] - Vec2(0.0, 4.0)).norm(), 0.0, 1e-12);  // front-left
  EXPECT_NEAR((c[2] - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c[3] - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_GT(core::cross(c[(i + 1) % 4] - c[i], c[(i + 2) % 4] - c[(i + 1) % 4]), 0.0);
  }
}

TEST(OrientedBox, SatMatchesBruteForceOnRandomCases) {
  core::Rng rng(2024);
  int overlapping = 0;
  for (int i = 0; i < 20000; ++i) {
    const OrientedBox a = random_box(rng, 4.0);
    const OrientedBox b = random_box(rng, 4.0);
    const bool expected = brute_overlap(corners(a), corners(b));
    ASSERT_EQ(overlaps(a, b), expected) << i;
    ASSERT_EQ(overlaps(b, a), expected) << i;
    overlapping += expected ? 1 : 0;
  }
  // Both outcomes are well represented.
  EXPECT_GT(overlapping, 4000);
  EXPECT_LT(overlapping, 16000);
}

TEST(OrientedBox, TouchingCountsJustMissingDoesNot) {
  // Axis-aligned, exactly representable: edges touching, corners touching.
  const OrientedBox a{{0.0, 0.0}, 0.0, 4.0, 2.0};
  EXPECT_TRUE(overlaps(a, OrientedBox{{4.0, 0.5}, 0.0, 4.0, 2.0}));  // edge to edge
  EXPECT_TRUE(overlaps(a, OrientedBox{{4.0, 2.0}, 0.0, 4.0, 2.0}));  // corner to corner
  EXPECT_TRUE(brute_overlap(corners(a), corners(OrientedBox{{4.0, 2.0}, 0.0, 4.0, 2.0})));
  EXPECT_FALSE(overlaps(a, OrientedBox{{4.0 + 1e-9, 0.5}, 0.0, 4.0, 2.0}));
  EXPECT_FALSE(overlaps(a, OrientedBox{{4.0, 2.0 + 1e-9}, 0.0, 4.0, 2.0}));
  EXPECT_DOUBLE_EQ(distance(a, OrientedBox{{4.0, 0.5}, 0.0, 4.0, 2.0}), 0.0);
  EXPECT_NEAR(distance(a, OrientedBox{{5.0, 3.0}, 0.0, 4.0, 2.0}), std::sqrt(2.0), 1e-12);

  // Rotated pairs placed at a controlled gap ±1e-7 m along a's length axis; the oracle agrees.
  core::Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    OrientedBox p = random_box(rng, 1.0);
    OrientedBox q = p;
    q.length_m = rng.uniform(0.5, 6.0);
    q.width_m = rng.uniform(0.3, 2.5);
    const Vec2 along = core::unit_from_heading(p.heading_rad);
    const Vec2 across(-along.y(), along.x());
    const double lateral = rng.uniform(-0.4, 0.4) * (p.width_m + q.width_m);
    for (const double gap : {-1e-7, 1e-7}) {
      q.centre = p.centre + (0.5 * (p.length_m + q.length_m) + gap) * along + lateral * across;
      EXPECT_EQ(overlaps(p, q), gap < 0.0) << i << " " << gap;
      EXPECT_EQ(brute_overlap(corners(p), corners(q)), gap < 0.0) << i << " " << gap;
      if (gap > 0.0) {
        EXPECT_NEAR(distance(p, q), gap, 1e-9);
      }
    }
  }
}

TEST(OrientedBox, DistanceMatchesSampledBoundary) {
  core::Rng rng(99);
  for (int i = 0; i < 2000; ++i) {
    const OrientedBox a = random_box(rng, 6.0);
    const OrientedBox b = random_box(rng, 6.0);
    const double d = distance(a, b);
    EXPECT_EQ(d == 0.0, overlaps(a, b));
    EXPECT_EQ(distance(b, a), d);
    if (d > 0.0) {
      const double sampled = sampled_distance(a, b, 600);
      // The sampled distance is an upper bound, within one sampling step (<= 1 cm).
      EXPECT_LE(d, sampled + 1e-12) << i;
      EXPECT_GE(d, sampled - 0.01) << i;
    }
  }
}

}  // namespace
}  // namespace crossplan::geometry
