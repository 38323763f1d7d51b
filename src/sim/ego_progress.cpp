#include "ego_progress.hpp"

#include <algorithm>

#include "crossplan/sumo/frames.hpp"

namespace crossplan::sim {

std::optional<double> distance_to_entry_m(const sumo::World& world, const Area& area, int path,
                                          const std::string& ego) {
  const road::RoadPath& p = area.paths.paths.at(static_cast<size_t>(path));
  const std::optional<double> d = world.driving_distance_m(
      ego, p.from_edge, area.entry_lane_length_m.at(static_cast<size_t>(path)));
  if (!d || *d < 0.0) {
    return std::nullopt;
  }
  return d;
}

EgoProgress::EgoProgress(const Area& area, int path, bool from_front)
    : area_(area), path_(path), from_front_(from_front) {}

double EgoProgress::progress_m(const sumo::World& world, const sumo::VehicleSnapshot& ego) const {
  const road::RoadPath& path = area_.paths.paths.at(static_cast<size_t>(path_));
  const auto& line = path.centreline;
  if (!entered(ego)) {
    if (const auto d = distance_to_entry_m(world, area_, path_, ego.id)) {
      return path.area_entry_m - *d - 0.5 * ego.length_m;
    }
  }
  // The front is on the lane (SUMO's position); the centre, the chord's midpoint, lies inside a
  // curve (model::PathTable::body_pose): with from_front the ego is half its length behind its
  // front's projection.
  const double half = from_front_ ? 0.5 * ego.length_m : 0.0;
  const core::Vec2 front =
      from_front_ ? sumo::front_from_centre(ego.centre_m, ego.heading_rad, ego.length_m)
                  : ego.centre_m;
  const double p = line.project(front).p_m;
  if (p <= 0.0) {
    return std::min(0.0, (front - line.position(0.0)).dot(line.heading(0.0))) - half;
  }
  if (p >= line.length()) {
    const double beyond = (front - line.position(line.length())).dot(line.heading(line.length()));
    return line.length() + std::max(0.0, beyond) - half;
  }
  return p - half;
}

bool EgoProgress::entered(const sumo::VehicleSnapshot& ego) const {
  const road::RoadPath& path = area_.paths.paths.at(static_cast<size_t>(path_));
  return ego.lane_id != path.lanes.front() &&
         std::find(path.lanes.begin(), path.lanes.end(), ego.lane_id) != path.lanes.end();
}

}  // namespace crossplan::sim
