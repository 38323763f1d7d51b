#pragma once
// Oriented bounding rectangles (vehicles) and their exact overlap test (separating axis theorem)
// for the crash check of paper § Reward. World frame, metres, heading CCW from +x.

#include <array>

#include "crossplan/core/vec2.hpp"

namespace crossplan::geometry {

struct OrientedBox {
  core::Vec2 centre = core::Vec2::Zero();  // geometric centre of the rectangle (m)
  double heading_rad = 0.0;                // direction of the length axis
  double length_m = 0.0;                   // extent along the heading
  double width_m = 0.0;                    // extent across it
};

// Exact SAT test on the 4 face normals; boxes that touch (share a boundary point) overlap.
bool overlaps(const OrientedBox& a, const OrientedBox& b);

// Minimum Euclidean distance between the two (filled) rectangles; 0 if they overlap.
double distance(const OrientedBox& a, const OrientedBox& b);

// The 4 corners, counter-clockwise: front-right, front-left, rear-left, rear-right.
std::array<core::Vec2, 4> corners(const OrientedBox& box);

}  // namespace crossplan::geometry
