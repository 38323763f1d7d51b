#pragma once
// A smooth planar path parametrized by arc length p (m): φ(p), ψ(p), κ(p) and the projection
// ε(x, y) of paper § Topology Discretization. Built from a SUMO lane-shape polyline: natural cubic
// splines x(t), y(t) through the polyline points (t = chord length), re-parametrized by true arc
// length and resampled on a uniform arc-length grid so evaluation is O(1). World frame: SUMO net
// coordinates (m); headings CCW from +x.

#include <cstddef>
#include <vector>

#include "crossplan/core/vec2.hpp"

namespace crossplan::geometry {

// Closest point of a path to a query point.
struct Projection {
  double p_m = 0.0;         // arc length of the closest point, in [0, length]
  double distance_m = 0.0;  // D: Euclidean distance from the query point to it
  core::Vec2 point = core::Vec2::Zero();
};

// Whether a polyline has fewer than 2 distinct points (a zero-length lane shape, say), so that no
// Path can be made of it. Throws core::Error for a non-finite point, as Path does.
bool is_degenerate(const std::vector<core::Vec2>& polyline);

class Path {
 public:
  // polyline: >= 2 distinct points (consecutive duplicates are dropped); else core::Error.
  explicit Path(const std::vector<core::Vec2>& polyline);

  double length() const { return length_; }
  // φ(p): position at arc length p (clamped to [0, length]).
  core::Vec2 position(double p) const;
  // ψ(p): unit tangent at p (clamped).
  core::Vec2 heading(double p) const;
  // Mathematical heading angle of ψ(p) (rad, CCW from +x).
  double heading_rad(double p) const;
  // κ(p): signed curvature (1/m), positive when turning left (CCW): the heading change over
  // p ± 3 m divided by the distance (clamped at the ends) (robust to centimetre wobbles of SUMO
  // shapes).
  double curvature(double p) const;
  // ε(x, y): the globally closest point of the path (to well below 1 mm; exact ties: any of them).
  Projection project(const core::Vec2& xy) const;

  // The input polyline after dropping consecutive duplicates.
  const std::vector<core::Vec2>& polyline() const { return polyline_; }
  // Arc length of each polyline() vertex (the path passes through them): same size as polyline().
  const std::vector<double>& vertex_p_m() const { return vertex_p_m_; }
  // Arc-length spacing of the internal sample grid (m).
  double sample_step_m() const { return step_m_; }

 private:
  struct Sample {
    core::Vec2 point;
    core::Vec2 tangent;  // unit
    double curvature = 0.0;
  };
  // Sample index and fraction in [0, 1] for arc length p.
  void locate(double p, std::size_t& index, double& fraction) const;

  std::vector<core::Vec2> polyline_;
  std::vector<double> vertex_p_m_;
  std::vector<Sample> samples_;  // at p = i * step_m_, i = 0..n-1, last one at p = length_
  // Projection blocks: bounding circle of samples [16 b, 16 b + 16].
  std::vector<core::Vec2> block_centre_;
  std::vector<double> block_radius_;
  double length_ = 0.0;
  double step_m_ = 0.0;
  double inv_step_ = 0.0;
};

}  // namespace crossplan::geometry
