// Frame conversions between SUMO (front bumper, navigation degrees) and crossplan.
#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/sumo/frames.hpp"

namespace crossplan::sumo {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_difference(double a, double b) {
  return std::abs(core::wrap_angle(a - b));
}

TEST(Frames, CompassPointsMapToMathematicalHeadings) {
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(0.0), kPi / 2), 0.0, 1e-12);     // north
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(90.0), 0.0), 0.0, 1e-12);        // east
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(180.0), -kPi / 2), 0.0, 1e-12);  // south
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(270.0), kPi), 0.0, 1e-12);       // west
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(45.0), kPi / 4), 0.0, 1e-12);    // NE
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(-90.0), kPi), 0.0, 1e-12);
  EXPECT_NEAR(angle_difference(heading_from_sumo_angle(450.0), 0.0), 0.0, 1e-12);
}

TEST(Frames, HeadingsStayWrapped) {
  for (double angle_deg = -720.0; angle_deg <= 720.0; angle_deg += 7.5) {
    const double h = heading_from_sumo_angle(angle_deg);
    EXPECT_LE(std::abs(h), kPi + 1e-12) << angle_deg;
  }
}

TEST(Frames, AngleRoundTrips) {
  for (double angle_deg = 0.0; angle_deg < 360.0; angle_deg += 3.25) {
    const double back = sumo_angle_from_heading(heading_from_sumo_angle(angle_deg));
    EXPECT_NEAR(back, angle_deg, 1e-9) << angle_deg;
    EXPECT_GE(back, 0.0);
    EXPECT_LT(back, 360.0);
  }
}

TEST(Frames, CentreIsHalfALengthBehindTheFrontBumper) {
  // Heading north-east: the centre lies L/2 back along (1, 1)/sqrt(2).
  const core::Vec2 front(10.0, 20.0);
  const core::Vec2 c = centre_from_front(front, heading_from_sumo_angle(45.0), 4.0);
  EXPECT_NEAR(c.x(), 10.0 - 2.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.y(), 20.0 - 2.0 / std::sqrt(2.0), 1e-12);
  // Heading south (SUMO 180°): the centre is north of the front bumper.
  const core::Vec2 s = centre_from_front(front, heading_from_sumo_angle(180.0), 5.0);
  EXPECT_NEAR(s.x(), 10.0, 1e-12);
  EXPECT_NEAR(s.y(), 22.5, 1e-12);
  EXPECT_NEAR((front_from_centre(s, heading_from_sumo_angle(180.0), 5.0) - front).norm(), 0.0,
              1e-12);
}

}  // namespace
}  // namespace crossplan::sumo
