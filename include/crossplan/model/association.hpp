#pragma once
// Which paths a measured vehicle may be on (issue 8 item 2; ModelConfig § Association): the gates
// IntersectionModel::intention_distribution and the Belief's weighting share.

#include <string_view>
#include <vector>

#include "crossplan/core/vec2.hpp"
#include "crossplan/model/measurement.hpp"
#include "crossplan/model/model_config.hpp"
#include "crossplan/model/path_table.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::model {

// cos(association_max_heading_deg): a path heading h passes when dot(h, measured) >= it (-1 at
// 180°: every heading passes).
double heading_gate_cos(const ModelConfig& config);

// The measured unit direction of travel: the heading, else the velocity's direction; (0, 0) when
// neither is known (then the heading gate lets everything pass).
core::Vec2 measured_direction(const VehicleMeasurement& z);

// Whether a path heading (hx, hy) (unit) passes the heading gate for `direction`.
inline bool passes_heading_gate(const core::Vec2& direction, double hx, double hy,
                                double gate_cos) {
  return direction.x() * hx + direction.y() * hy >= gate_cos ||
         (direction.x() == 0.0 && direction.y() == 0.0);
}

// Per path 1 if the path may carry the vehicle measured as z, else 0. Class gate (always on): the
// path allows z's vehicle class (a car is never on a bus lane's path; an unknown class passes).
// Lane gate: the path runs on z.lane_id; every path passes it when the lane is unknown,
// association_by_lane is 0, or the path set names no lanes.
void lane_gate(const road::PathSet& paths, const ModelConfig& config, const VehicleMeasurement& z,
               std::vector<char>& mask);

}  // namespace crossplan::model
