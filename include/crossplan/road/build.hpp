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

// Whether a signal controls the junction (type traffic_light*, rail_signal, rail_crossing): the
// ego has no right-of-way question to plan there, so it is never (part of) an area.
bool signalized(const Junction& junction);

// The default area for a route: the first junction on the route that is not traffic-light
// controlled and where the route's connection must yield to other vehicles (a response bit of a
// vehicle link, or a stop sign s / all-way stop w with vehicle foes; pedestrian crossings do
// not count),
// expanded to all nodes of its <roundabout> if it is part of one. Throws core::Error for an
// unknown route edge, two consecutive route edges without a connection, or no such junction on
// the route (the error lists the junctions the route crosses, with their types).
std::vector<std::string> default_area(const Net& net, const std::vector<std::string>& route_edges);

// The junctions a route crosses, in order (the `to` junction of every edge but the last).
// Throws core::Error for an unknown route edge.
std::vector<std::string> route_junctions(const Net& net,
                                         const std::vector<std::string>& route_edges);

}  // namespace crossplan::road
