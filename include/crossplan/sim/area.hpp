#pragma once
// The intersection area of a run: the path set of the scenario's junctions (or the default area
// on the ego's route) and which of its paths the ego drives.

#include <string>
#include <unordered_set>
#include <vector>

#include "crossplan/core/vec2.hpp"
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
  // The paths that follow the ego's route (ego_path among them): parallel entry lanes. Until the
  // ego enters the area, its path is the one starting on the lane it drives on.
  std::vector<int> route_paths;
  // Per path: the length (m) of its entry lane (the area's entry is that lane's end).
  std::vector<double> entry_lane_length_m;
  core::Vec2 centre_m = core::Vec2::Zero();  // mean position of the area's junctions
  double radius_m = 0.0;                     // largest distance of a junction from centre_m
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
// one containing preferred_lane if any, else the first; paths cars may drive first (the ego is a
// car: a bus lane's path is the ego's only when no other follows its route). -1 when none does.
int find_route_path(const road::PathSet& paths, const std::vector<std::string>& route_edges,
                    const std::string& preferred_lane = "");

// Builds the path set of `junctions` (or, when empty, road::default_area on the ego's route),
// with a run-in of tracking_range_m(net, junctions, config), and finds the ego's path (the one
// starting on ego_lane if several follow the route). Throws core::Error (prefixed with
// `context`, e.g. the scenario file) naming: a junction id not in the net; named junctions none
// of which lies on the route (listing those it crosses); a route that meets no junction where it
// must yield (listing those it crosses); no path of the area following the route.
Area build_area(const road::Net& net, const std::vector<std::string>& junctions,
                const std::string& ego, const std::vector<std::string>& route_edges,
                const RunConfig& config, const std::string& context,
                const std::string& ego_lane = "");

// The same on the scenario's net and junctions (offline tools: the route from the route files).
Area build_area(const ScenarioSpec& spec, const std::vector<std::string>& route_edges,
                const RunConfig& config);

// The path the ego drives while it is on `lane`: among area.route_paths the one whose entry lane
// it is; `current` otherwise (the ego has not reached the entry lane, or is past it).
int path_for_lane(const Area& area, const std::string& lane, int current);

}  // namespace crossplan::sim
