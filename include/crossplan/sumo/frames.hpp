#pragma once
// Conversions between SUMO's vehicle frame and crossplan's (DESIGN.md § Conventions): SUMO
// reports the centre of the front bumper and a navigation angle (degrees, 0 = north, clockwise);
// crossplan uses the box centre and mathematical headings (radians, CCW from +x, in (-pi, pi]).

#include "crossplan/core/vec2.hpp"

namespace crossplan::sumo {

// Mathematical heading (rad, CCW from +x, wrapped to (-pi, pi]) of a SUMO angle (deg, 0 = north,
// clockwise).
double heading_from_sumo_angle(double angle_deg);

// SUMO angle (deg, 0 = north, clockwise, in [0, 360)) of a mathematical heading (rad).
double sumo_angle_from_heading(double heading_rad);

// Box centre of a vehicle of length_m whose front bumper is at front_m and which points along
// heading_rad: centre = front - length/2 * (cos heading, sin heading).
core::Vec2 centre_from_front(const core::Vec2& front_m, double heading_rad, double length_m);

// The inverse: front bumper = centre + length/2 * (cos heading, sin heading).
core::Vec2 front_from_centre(const core::Vec2& centre_m, double heading_rad, double length_m);

}  // namespace crossplan::sumo
