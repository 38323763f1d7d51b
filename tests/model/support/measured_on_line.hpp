#pragma once
// A vehicle measured exactly on a path's centreline, for the model's and the planner's tests.

#include <string>

#include "crossplan/core/rng.hpp"
#include "crossplan/core/vec2.hpp"
#include "crossplan/geometry/path.hpp"
#include "crossplan/model/measurement.hpp"

namespace crossplan::model::testing {

// A 5 m × 1.8 m vehicle `id` measured exactly at arc length p_m (m) of `line`, moving along it at
// v_mps (m/s); position and velocity in the line's frame (the net's).
inline VehicleMeasurement measured_on_line(const geometry::Path& line, const std::string& id,
                                           double p_m, double v_mps) {
  VehicleMeasurement z;
  z.id = id;
  z.position_m = line.position(p_m);
  z.heading = line.heading(p_m);
  z.velocity_mps = v_mps * z.heading;
  z.length_m = 5.0;
  z.width_m = 1.8;
  return z;
}

// The same with noise N(0, sd²) on each position and velocity component (sd = 0.1: the filter's
// R in the default configuration), drawn from `noise`: position x, y, then velocity x, y.
inline VehicleMeasurement noisy_measured_on_line(const geometry::Path& line, const std::string& id,
                                                 double p_m, double v_mps, core::Rng& noise,
                                                 double sd = 0.1) {
  VehicleMeasurement z = measured_on_line(line, id, p_m, v_mps);
  z.position_m = z.position_m + core::Vec2(sd * noise.normal(), sd * noise.normal());
  z.velocity_mps = z.velocity_mps + core::Vec2(sd * noise.normal(), sd * noise.normal());
  return z;
}

}  // namespace crossplan::model::testing
