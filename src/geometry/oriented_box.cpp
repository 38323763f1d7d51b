#include "crossplan/geometry/oriented_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossplan::geometry {
namespace {

using core::Vec2;

// Projection interval of a box onto unit axis n.
void project_box(const OrientedBox& box, const Vec2& n, double& lo, double& hi) {
  const Vec2 u = core::unit_from_heading(box.heading_rad);
  const Vec2 v(-u.y(), u.x());
  const double centre = box.centre.dot(n);
  const double extent =
      0.5 * box.length_m * std::abs(u.dot(n)) + 0.5 * box.width_m * std::abs(v.dot(n));
  lo = centre - extent;
  hi = centre + extent;
}

double point_segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len_sq = ab.squaredNorm();
  const double f = len_sq > 0.0 ? std::clamp((q - a).dot(ab) / len_sq, 0.0, 1.0) : 0.0;
  return (a + f * ab - q).norm();
}

}  // namespace

std::array<Vec2, 4> corners(const OrientedBox& box) {
  const Vec2 along = core::unit_from_heading(box.heading_rad);
  const Vec2 u = along * (0.5 * box.length_m);
  const Vec2 w = Vec2(-along.y(), along.x()) * (0.5 * box.width_m);
  return {box.centre + u - w, box.centre + u + w, box.centre - u + w, box.centre - u - w};
}

bool overlaps(const OrientedBox& a, const OrientedBox& b) {
  // Separating axis theorem: two convex rectangles are disjoint iff their projections are
  // disjoint on one of the 4 face normals. Touching intervals count as overlapping.
  const std::array<Vec2, 4> axes = {
      core::unit_from_heading(a.heading_rad),
      core::unit_from_heading(a.heading_rad + 0.5 * 3.14159265358979323846),
      core::unit_from_heading(b.heading_rad),
      core::unit_from_heading(b.heading_rad + 0.5 * 3.14159265358979323846)};
  for (const Vec2& n : axes) {
    double a_lo = 0.0;
    double a_hi = 0.0;
    double b_lo = 0.0;
    double b_hi = 0.0;
    project_box(a, n, a_lo, a_hi);
    project_box(b, n, b_lo, b_hi);
    if (a_hi < b_lo || b_hi < a_lo) {
      return false;
    }
  }
  return true;
}

double distance(const OrientedBox& a, const OrientedBox& b) {
  if (overlaps(a, b)) {
    return 0.0;
  }
  // Disjoint convex polygons: the minimum distance is attained between a vertex of one and an
  // edge of the other.
  const auto ca = corners(a);
  const auto cb = corners(b);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < 4; ++i) {
    for (size_t j = 0; j < 4; ++j) {
      best = std::min(best, point_segment_distance(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, point_segment_distance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

}  // namespace crossplan::geometry
