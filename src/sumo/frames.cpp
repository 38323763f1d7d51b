#include "crossplan/sumo/frames.hpp"

#include <cmath>

namespace crossplan::sumo {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
}  // namespace

double heading_from_sumo_angle(double angle_deg) {
  return core::wrap_angle((90.0 - angle_deg) * kRadPerDeg);
}

double sumo_angle_from_heading(double heading_rad) {
  double angle_deg = std::fmod(90.0 - heading_rad / kRadPerDeg, 360.0);
  if (angle_deg < 0.0) {
    angle_deg += 360.0;
  }
  return angle_deg >= 360.0 ? 0.0 : angle_deg;
}

core::Vec2 centre_from_front(const core::Vec2& front_m, double heading_rad, double length_m) {
  return front_m - 0.5 * length_m * core::unit_from_heading(heading_rad);
}

core::Vec2 front_from_centre(const core::Vec2& centre_m, double heading_rad, double length_m) {
  return centre_m + 0.5 * length_m * core::unit_from_heading(heading_rad);
}

}  // namespace crossplan::sumo
