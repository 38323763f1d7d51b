#include "crossplan/sim/area.hpp"

#include <algorithm>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "crossplan/road/tracking_range.hpp"

namespace crossplan::sim {
namespace {

std::string join(const std::vector<std::string>& items, const char* separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    out += (i ? separator : "") + items[i];
  }
  return out;
}

bool follows_route(const road::RoadPath& path, const std::vector<std::string>& route) {
  if (!path.leaves_area) {
    return false;  // no ego path: it ends inside the area (road::RoadPath)
  }
  size_t position = 0;  // route index the path has reached
  bool started = false;
  for (const auto& lane : path.lanes) {
    if (!lane.empty() && lane.front() == ':') {
      continue;  // internal lanes: not route edges
    }
    const std::string edge = edge_of_lane(lane);
    const auto it = std::find(route.begin() + static_cast<long>(position), route.end(), edge);
    if (it == route.end()) {
      return false;
    }
    position = static_cast<size_t>(it - route.begin());
    started = true;
  }
  return started;
}

// find_route_path among the paths some of `classes` may drive.
int route_path_of(const road::PathSet& paths, const std::vector<std::string>& route_edges,
                  const std::string& preferred_lane, road::VClasses classes) {
  int found = -1;
  for (size_t i = 0; i < paths.paths.size(); ++i) {
    const auto& path = paths.paths[i];
    if ((path.vclasses & classes) == 0 || !follows_route(path, route_edges)) {
      continue;
    }
    const bool preferred =
        !preferred_lane.empty() &&
        std::find(path.lanes.begin(), path.lanes.end(), preferred_lane) != path.lanes.end();
    if (preferred) {
      return static_cast<int>(i);
    }
    if (found < 0) {
      found = static_cast<int>(i);
    }
  }
  return found;
}

}  // namespace

std::string edge_of_lane(const std::string& lane_id) {
  const auto underscore = lane_id.rfind('_');
  return underscore == std::string::npos ? lane_id : lane_id.substr(0, underscore);
}

int find_route_path(const road::PathSet& paths, const std::vector<std::string>& route_edges,
                    const std::string& preferred_lane) {
  for (const road::VClasses classes : {road::kPassenger, road::kAllVClasses}) {
    const int found = route_path_of(paths, route_edges, preferred_lane, classes);
    if (found >= 0) {
      return found;
    }
  }
  return -1;
}

}  // namespace crossplan::sim

namespace crossplan::sim {

double tracking_range_m(const road::Net& net, const std::vector<std::string>& junctions,
                        const RunConfig& config) {
  const auto& actions = config.model.actions_mps2;
  const double strongest =
      actions.empty() ? 0.0 : *std::min_element(actions.begin(), actions.end());
  if (!(strongest < 0.0)) {
    throw core::Error(
        "model.actions_mps2 has no braking action (< 0): the tracking range needs "
        "the ego's deceleration");
  }
  const double lookahead_s = config.planner.horizon * config.planner.dt_s;
  const double range =
      road::tracking_range_m(road::area_speed_limit_mps(net, junctions), -strongest, lookahead_s);
  return std::max(range, road::BuildOptions{}.run_in_m);
}

namespace {

// core::Error unless one of the named junctions lies on the route.
void require_on_route(const road::Net& net, const std::vector<std::string>& junctions,
                      const std::string& ego, const std::vector<std::string>& route_edges,
                      const std::string& context) {
  const std::vector<std::string> crossed = road::route_junctions(net, route_edges);
  for (const std::string& j : junctions) {
    if (std::find(crossed.begin(), crossed.end(), j) != crossed.end()) {
      return;
    }
  }
  throw core::Error(context + ": junctions " + join(junctions, ",") +
                    ": none lies on the route of ego '" + ego + "' (it crosses " +
                    (crossed.empty() ? std::string("no junction") : join(crossed, ", ")) + ")");
}

std::vector<std::string> area_junctions(const road::Net& net, const std::vector<std::string>& named,
                                        const std::string& ego,
                                        const std::vector<std::string>& route_edges,
                                        const std::string& context) {
  if (named.empty()) {
    try {
      return road::default_area(net, route_edges);
    } catch (const core::Error& e) {
      throw core::Error(context + ": ego '" + ego + "': " + e.what());
    }
  }
  for (const std::string& j : named) {
    if (!net.has_junction(j)) {
      throw core::Error(context + ": junction '" + j + "' is not in " + net.file.string());
    }
    if (road::signalized(net.junction(j))) {
      throw core::Error(context + ": junction '" + j + "' is signal-controlled (type " +
                        net.junction(j).type +
                        "): crossplan plans where the ego must yield without a signal, and the "
                        "default area skips such junctions too; name unsignalized ones");
    }
  }
  require_on_route(net, named, ego, route_edges, context);
  return named;
}

}  // namespace

Area build_area(const road::Net& net, const std::vector<std::string>& named_junctions,
                const std::string& ego, const std::vector<std::string>& route_edges,
                const RunConfig& config, const std::string& context, const std::string& ego_lane) {
  const std::vector<std::string> junctions =
      area_junctions(net, named_junctions, ego, route_edges, context);
  Area area;
  try {
    area.tracking_range_m = tracking_range_m(net, junctions, config);
    road::BuildOptions build;
    build.run_in_m = area.tracking_range_m;
    area.paths = road::build_path_set(net, junctions, build);
  } catch (const core::Error& e) {
    throw core::Error(context + ": junctions " + join(junctions, ",") + " in " + net.file.string() +
                      ": " + e.what());
  }
  area.ego_path = find_route_path(area.paths, route_edges, ego_lane);
  if (area.ego_path < 0) {
    throw core::Error(context + ": no path through the area " + join(junctions, ",") +
                      " follows the route of ego '" + ego + "' (" + join(route_edges, " ") + ")");
  }
  for (size_t i = 0; i < area.paths.paths.size(); ++i) {
    const auto& path = area.paths.paths[i];
    area.lanes.insert(path.lanes.begin(), path.lanes.end());
    area.entry_lane_length_m.push_back(net.lane(path.lanes.front()).length_m);
    if (follows_route(path, route_edges)) {
      area.route_paths.push_back(static_cast<int>(i));
    }
  }
  for (const std::string& j : junctions) {
    area.centre_m += net.junction(j).position / static_cast<double>(junctions.size());
  }
  for (const std::string& j : junctions) {
    area.radius_m = std::max(area.radius_m, (net.junction(j).position - area.centre_m).norm());
  }
  return area;
}

Area build_area(const ScenarioSpec& spec, const std::vector<std::string>& route_edges,
                const RunConfig& config) {
  return build_area(road::read_net(spec.net_file), spec.junctions, spec.ego, route_edges, config,
                    spec.ini_file.string());
}

int path_for_lane(const Area& area, const std::string& lane, int current) {
  for (const int i : area.route_paths) {
    if (area.paths.paths[static_cast<size_t>(i)].lanes.front() == lane) {
      return i;
    }
  }
  return current;
}

}  // namespace crossplan::sim
