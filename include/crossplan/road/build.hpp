#pragma once
// Building the PathSet of an area (a set of junction ids) from a Net (paper § Topology
// Discretization):
// - paths: every simple lane sequence from a lane entering the area (a normal edge from outside
//   to an area junction) to a lane leaving it, following connections and their internal lanes
//   (and, in a multi-node area, the lanes between area junctions); no lane changes; passenger
//   lanes only. Centreline = last run_in_m of the entry lane + internal (and ring) lanes + first
//   run_out_m of the exit lane.
// - conflicts: for each pair, zones where their lane polygons overlap or lanes are common
//   (road/conflicts.hpp), with the priority from the junction's <request> bits.
// - overlap_coefficient: road/overlap.hpp.

#include <string>
#include <vector>

#include "crossplan/road/net.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::road {

struct BuildOptions {
  double run_in_m = 50.0;   // length of the entry lane's tail (limited by the lane's length)
  double run_out_m = 30.0;  // length of the exit lane's head (limited by the lane's length)
};

// Throws core::Error: an empty area, an unknown junction id (named), an area no passenger lane
// enters (named), or no path through it.
PathSet build_path_set(const Net& net, const std::vector<std::string>& junctions,
                       const BuildOptions& options = {});

// The default area for a route: the first unsignalized junction on the route where the route's
// connection must yield (state m, =, s, w, Z or a non-empty response, with foes), expanded to
// all nodes of its <roundabout> if it is part of one. Throws core::Error for an unknown route
// edge, two consecutive route edges without a connection, or no such junction on the route.
std::vector<std::string> default_area(const Net& net, const std::vector<std::string>& route_edges);

}  // namespace crossplan::road
