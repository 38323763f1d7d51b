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

  // The sample values (for building other tables on the same grid).
  const std::vector<PathPose>& samples() const { return poses_; }

 private:
  std::vector<PathPose> poses_;  // at p = i * step_m_, the last one at p = length_m_
  double length_m_ = 0.0;
  double step_m_ = 0.0;
  double inv_step_ = 0.0;
};

}  // namespace crossplan::model
