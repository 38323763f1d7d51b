#pragma once
// A path sampled on a fine uniform arc-length grid for O(1), inline, allocation-free lookups of
// position and heading in the planner's hot loop.

#include <algorithm>
#include <cmath>
#include <vector>

#include "crossplan/geometry/path.hpp"

namespace crossplan::model {

// Position (m) and unit heading on a path, world frame.
struct PathPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double hx = 1.0;
  double hy = 0.0;
};

class PathTable {
 public:
  // Samples path at every step_m (> 0) and at its end.
  PathTable(const geometry::Path& path, double step_m);

  double length_m() const { return length_m_; }
  double step_m() const { return step_m_; }

  // φ(p) and ψ(p) by linear interpolation between samples; p clamped to [0, length].
  PathPose pose(double p_m) const {
    const double s = std::clamp(p_m, 0.0, length_m_) * inv_step_;
    auto i = static_cast<std::size_t>(s);
    if (i + 1 >= poses_.size()) {
      i = poses_.size() - 2;
    }
    const double f = std::min(1.0, s - static_cast<double>(i));
    const PathPose& a = poses_[i];
    const PathPose& b = poses_[i + 1];
    return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), a.hx + f * (b.hx - a.hx),
            a.hy + f * (b.hy - a.hy)};
  }

  // The box of a vehicle of length_m whose centre is at arc length p_m, as SUMO places it: its
  // front at p + length/2 and its back at p - length/2 on the path (beyond an end, on the end's
  // tangent), the box on the chord between them (SUMO's position is the front on its lane, its
  // angle that of the chord from the back to the front). Centre = the chord's midpoint, heading =
  // the chord's direction; on a straight path that is pose(p_m). In a curve of radius r the
  // centre lies length²/(8 r) inside it (0.3 m on a 10 m turn, 1 m and more on a U-turn).
  PathPose body_pose(double p_m, double length_m) const {
    const double half = 0.5 * length_m;
    const PathPose front = extended_pose(p_m + half);
    const PathPose back = extended_pose(p_m - half);
    const double dx = front.x_m - back.x_m;
    const double dy = front.y_m - back.y_m;
    const double chord = std::sqrt(dx * dx + dy * dy);
    if (!(chord > 1e-6)) {
      return pose(p_m);
    }
    return {0.5 * (front.x_m + back.x_m), 0.5 * (front.y_m + back.y_m), dx / chord, dy / chord};
  }

  // The sample values (for building other tables on the same grid).
  const std::vector<PathPose>& samples() const { return poses_; }

 private:
  // pose(p) on the path, beyond its ends on the end's tangent (heading that of the end).
  PathPose extended_pose(double p_m) const {
    const double beyond = p_m < 0.0 ? p_m : (p_m > length_m_ ? p_m - length_m_ : 0.0);
    PathPose q = pose(p_m);
    q.x_m += beyond * q.hx;
    q.y_m += beyond * q.hy;
    return q;
  }

  std::vector<PathPose> poses_;  // at p = i * step_m_, the last one at p = length_m_
  double length_m_ = 0.0;
  double step_m_ = 0.0;
  double inv_step_ = 0.0;
};

}  // namespace crossplan::model
