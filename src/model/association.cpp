// Association gates (association.hpp) and IntersectionModel::intention_distribution, which applies
// them before the paper's P(i, μ).
#include "crossplan/model/association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "crossplan/model/intention.hpp"
#include "crossplan/model/intersection_model.hpp"

namespace crossplan::model {

double heading_gate_cos(const ModelConfig& config) {
  if (config.association_max_heading_deg >= 180.0) {
    return -1.0 - 1e-9;
  }
  return std::cos(config.association_max_heading_deg * std::numbers::pi / 180.0);
}

core::Vec2 measured_direction(const VehicleMeasurement& z) {
  for (const core::Vec2& v : {z.heading, z.velocity_mps}) {
    const double norm = v.norm();
    if (norm > 1e-9 && std::isfinite(norm)) {
      return v / norm;
    }
  }
  return core::Vec2::Zero();
}

void lane_gate(const road::PathSet& paths, const ModelConfig& config, const VehicleMeasurement& z,
               std::vector<char>& mask) {
  mask.assign(paths.paths.size(), 1);
  if (z.lane_id.empty() || config.association_by_lane == 0) {
    // the lane gate lets every path pass
  } else {
    bool named = false;
    for (std::size_t j = 0; j < paths.paths.size(); ++j) {
      const auto& lanes = paths.paths[j].lanes;
      named = named || !lanes.empty();
      mask[j] = std::find(lanes.begin(), lanes.end(), z.lane_id) != lanes.end() ? 1 : 0;
    }
    if (!named) {
      mask.assign(paths.paths.size(), 1);
    }
  }
  if (z.vclass != 0) {
    for (std::size_t j = 0; j < paths.paths.size(); ++j) {
      mask[j] = (paths.paths[j].vclasses & z.vclass) != 0 ? mask[j] : 0;
    }
  }
}

IntersectionModel::Association IntersectionModel::associate(const VehicleMeasurement& z) const {
  const std::size_t m = paths_.paths.size();
  Association out;
  out.p_m.assign(m, 0.0);
  out.distance_m.assign(m, 0.0);
  std::vector<double>& distance = out.distance_m;
  std::vector<double> alpha(m);
  std::vector<double> q(m, 0.0);
  std::vector<char> on_lane;
  lane_gate(paths_, config_, z, on_lane);
  const core::Vec2 direction = measured_direction(z);
  const bool has_heading = direction.norm() > 0.5;
  const double gate_cos = heading_gate_cos(config_);
  // With sumo_bodies SUMO's measured centre is the midpoint of the chord from the back to the
  // front, which lies inside a curve (PathTable::body_pose); the front is on the lane: the
  // vehicle is where its front projects, half its length back.
  const double half_length = config_.sumo_bodies == 1
                                 ? 0.5 * (z.length_m > 0.0 ? z.length_m : config_.default_length_m)
                                 : 0.0;
  const core::Vec2 front = z.position_m + half_length * direction;
  bool any = false;
  for (std::size_t j = 0; j < m; ++j) {
    const geometry::Path& path = paths_.paths[j].centreline;
    const geometry::Projection proj = path.project(front);
    const double p = std::clamp(proj.p_m - half_length, 0.0, path.length());
    const PathPose body =
        body_pose(static_cast<int>(j), p, z.length_m > 0.0 ? z.length_m : config_.default_length_m);
    const core::Vec2 h =
        config_.sumo_bodies == 1 ? core::Vec2(body.hx, body.hy) : path.heading(proj.p_m);
    distance[j] = proj.distance_m;
    out.p_m[j] = p;
    alpha[j] = has_heading ? direction.dot(h) : 1.0;
    const bool gated = proj.distance_m <= config_.max_path_distance_m && on_lane[j] != 0 &&
                       passes_heading_gate(direction, h.x(), h.y(), gate_cos);
    if (gated) {
      q[j] = paths_.overlap_coefficient[j];
      any = true;
    }
  }
  out.intention =
      any ? model::intention_distribution(distance, alpha, q) : std::vector<double>(m, 0.0);
  return out;
}

}  // namespace crossplan::model
