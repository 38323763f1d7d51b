// Uniform arc-length sampling of a geometry::Path.
#include "crossplan/model/path_table.hpp"

#include "crossplan/core/error.hpp"

namespace crossplan::model {

PathTable::PathTable(const geometry::Path& path, double step_m) : length_m_(path.length()) {
  CROSSPLAN_ASSERT(step_m > 0.0, "PathTable: step must be > 0");
  CROSSPLAN_ASSERT(length_m_ > 0.0, "PathTable: path of zero length");
  const auto intervals = static_cast<std::size_t>(std::ceil(length_m_ / step_m));
  const std::size_t n = std::max<std::size_t>(1, intervals) + 1;
  step_m_ = length_m_ / static_cast<double>(n - 1);
  inv_step_ = 1.0 / step_m_;
  poses_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double p = i + 1 == n ? length_m_ : static_cast<double>(i) * step_m_;
    const core::Vec2 xy = path.position(p);
    const core::Vec2 h = path.heading(p);
    poses_.push_back({xy.x(), xy.y(), h.x(), h.y()});
  }
}

}  // namespace crossplan::model
