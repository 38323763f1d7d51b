#pragma once
// Structural checks of a path set against its net, shared by the road tests.

#include <string>

#include "crossplan/road/net.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::road::testing {

// "" when every consecutive lane pair of the path is joined by a connection of the net (a via
// lane or a direct connection), else a description of the first gap.
std::string connection_gap(const Net& net, const RoadPath& path);

// Relative difference between the centreline length and the SUMO lane lengths of the parts used
// (entry lane tail, whole internal/ring lanes, exit lane head), lengths of the lane shapes (which
// equal SUMO's length attribute in netconvert-made nets; real nets may override the attribute).
double relative_length_error(const Net& net, const RoadPath& path, double run_in_m,
                             double run_out_m);

// Arc lengths (on a and b) of the closest approach of the two centrelines between the given
// intervals, by brute force on a 5 cm grid.
struct Crossing {
  double a_m = 0.0;
  double b_m = 0.0;
  double distance_m = 0.0;
};
Crossing closest_approach(const RoadPath& a, double a_from, double a_to, const RoadPath& b,
                          double b_from, double b_to);

}  // namespace crossplan::road::testing
