#include "ego_progress.hpp"

#include <algorithm>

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

EgoProgress::EgoProgress(const Area& area, int path) : area_(area), path_(path) {}

double EgoProgress::progress_m(const sumo::World& world, const sumo::VehicleSnapshot& ego) const {
  const road::RoadPath& path = area_.paths.paths.at(static_cast<size_t>(path_));
  const auto& line = path.centreline;
  if (!entered(ego)) {
    if (const auto d = distance_to_entry_m(world, area_, path_, ego.id)) {
      return path.area_entry_m - *d - 0.5 * ego.length_m;
    }
  }
  const double p = line.project(ego.centre_m).p_m;
  if (p <= 0.0) {
    return std::min(0.0, (ego.centre_m - line.position(0.0)).dot(line.heading(0.0)));
  }
  if (p >= line.length()) {
    const double beyond =
        (ego.centre_m - line.position(line.length())).dot(line.heading(line.length()));
    return line.length() + std::max(0.0, beyond);
  }
  return p;
}

bool EgoProgress::entered(const sumo::VehicleSnapshot& ego) const {
  const road::RoadPath& path = area_.paths.paths.at(static_cast<size_t>(path_));
  return ego.lane_id != path.lanes.front() &&
         std::find(path.lanes.begin(), path.lanes.end(), ego.lane_id) != path.lanes.end();
}

}  // namespace crossplan::sim
