#pragma once
// The intersection area of a run: the path set of the scenario's junctions (or the default area
// on the ego's route) and which of its paths the ego drives.

#include <string>
#include <unordered_set>
#include <vector>

#include "crossplan/road/net.hpp"
#include "crossplan/road/path_set.hpp"
#include "crossplan/sim/run_config.hpp"
#include "crossplan/sim/scenario.hpp"

namespace crossplan::sim {

struct Area {
  road::PathSet paths;
  int ego_path = -1;                      // index into paths.paths
  std::unordered_set<std::string> lanes;  // every lane of every path (what "in the area" means)
  double tracking_range_m = 0.0;          // the paths' run-in (tracking_range_m below)
};

// The tracking range of a run in an area (m; road/tracking_range.hpp): road::tracking_range_m of
// the area's highest lane speed limit, the ego's strongest braking in model.actions_mps2 and the
// planner's lookahead planner.horizon * planner.dt_s; at least road::BuildOptions{}.run_in_m.
// The paths' run-in is this long (where the entry lanes are), so every vehicle that can reach a
// conflict zone before the ego could stop for it is tracked. core::Error naming
// model.actions_mps2 when it has no braking action; an unknown junction is named.
double tracking_range_m(const road::Net& net, const std::vector<std::string>& junctions,
                        const RunConfig& config);

// The edge of a SUMO lane id ("E1_0" -> "E1", ":J_3_0" -> ":J_3").
std::string edge_of_lane(const std::string& lane_id);

// The index of the path that follows the route: its normal (non-internal) lanes lie on route
// edges, in route order, from its from_edge to its to_edge. Among several (parallel lanes) the
// one containing preferred_lane if any, else the first. -1 when none follows the route.
int find_route_path(const road::PathSet& paths, const std::vector<std::string>& route_edges,
                    const std::string& preferred_lane = "");

// Reads the scenario's net, builds the path set of its junctions (spec.junctions, or the default
// area on the ego route when empty) with a run-in of tracking_range_m(net, junctions, config) and
// finds the ego's path. Throws core::Error naming the junction id not in the net, or the ego and
// its route when no path of the area follows it.
Area build_area(const ScenarioSpec& spec, const std::vector<std::string>& route_edges,
                const RunConfig& config);

}  // namespace crossplan::sim
