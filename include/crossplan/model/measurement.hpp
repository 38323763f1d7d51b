#pragma once
// What the closed loop hands the belief about one other vehicle at one time (world frame).

#include <string>

#include "crossplan/core/vec2.hpp"
#include "crossplan/road/vclass.hpp"

namespace crossplan::model {

struct VehicleMeasurement {
  std::string id;                                // SUMO vehicle id (stable while in view)
  core::Vec2 position_m = core::Vec2::Zero();    // centre of the vehicle's box (not the bumper)
  core::Vec2 velocity_mps = core::Vec2::Zero();  // velocity vector
  core::Vec2 heading = core::Vec2::UnitX();      // unit heading (normalised by the belief)
  double length_m = 0.0;                         // box; 0 = ModelConfig::default_length_m
  double width_m = 0.0;                          // 0 = ModelConfig::default_width_m
  double tau_s = 0.0;         // the driver's time headway (SUMO's vType tau, s); 0 = unknown
  double decel_mps2 = 0.0;    // its comfortable deceleration (SUMO's vType decel); 0 = unknown
  std::string lane_id;        // SUMO lane it is on; "" = unknown
  road::VClasses vclass = 0;  // its SUMO vehicle class (one bit, road/vclass.hpp); 0 = unknown
};

}  // namespace crossplan::model
