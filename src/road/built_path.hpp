#pragma once
// Internal to road: a path under construction with what the conflict search needs beyond
// RoadPath (the links it takes and where each lane lies on its centreline).

#include <string>
#include <vector>

#include "crossplan/road/net.hpp"
#include "crossplan/road/path_set.hpp"

namespace crossplan::road::detail {

struct PathLink {
  int connection = -1;    // index into Net::connections (from a normal lane)
  std::string junction;   // where the link is
  int link_index = -1;    // row of the junction's <request>
  size_t first_lane = 0;  // index into RoadPath::lanes of its first internal lane (or to-lane)
  size_t last_lane = 0;   // index of the last internal lane (== first_lane - 1 without via)
};

struct LanePiece {
  int lane = -1;        // index into Net::lanes
  double from_m = 0.0;  // arc-length interval on the centreline
  double to_m = 0.0;
  double shape_from_m = 0.0;  // the part of the lane's own shape used (run-in/out are partial)
  double shape_to_m = 0.0;
};

struct BuiltPath {
  RoadPath road;
  std::vector<LanePiece> pieces;  // one per road.lanes entry
  std::vector<PathLink> links;    // in driving order
};

// Conflict zones of every pair (a < b), with priorities from the junctions' <request> bits.
std::vector<Conflict> find_conflicts(const Net& net, const std::vector<BuiltPath>& paths);

}  // namespace crossplan::road::detail
