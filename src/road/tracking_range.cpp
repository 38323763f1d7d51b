// tracking_range_m and area_speed_limit_mps (tracking_range.hpp).
#include "crossplan/road/tracking_range.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "crossplan/core/error.hpp"

namespace crossplan::road {
namespace {

void require_positive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw core::Error(std::string("tracking_range_m: ") + name + " = " + std::to_string(value) +
                      ", needs a finite value > 0");
  }
}

}  // namespace

double tracking_range_m(double approach_speed_mps, double ego_decel_mps2, double lookahead_s) {
  require_positive(approach_speed_mps, "approach speed (m/s)");
  require_positive(ego_decel_mps2, "ego deceleration (m/s^2)");
  require_positive(lookahead_s, "lookahead (s)");
  return approach_speed_mps * (lookahead_s + approach_speed_mps / ego_decel_mps2);
}

double area_speed_limit_mps(const Net& net, const std::vector<std::string>& junctions) {
  std::unordered_set<std::string> area;
  for (const std::string& id : junctions) {
    area.insert(net.junction(id).id);  // throws for an unknown id
  }
  double fastest = 0.0;
  bool entered = false;
  for (const Edge& edge : net.edges) {
    const bool enters = edge.is_normal() && area.contains(edge.to) && !area.contains(edge.from);
    const bool inside = area.contains(edge.to) && area.contains(edge.from);
    if (!enters && !inside) {
      continue;
    }
    for (const int index : edge.lanes) {
      const Lane& lane = net.lanes[static_cast<std::size_t>(index)];
      if (lane.allows(road_vehicle_classes())) {
        fastest = std::max(fastest, lane.speed_mps);  // a bus lane's buses are tracked too
      }
      entered = entered || (enters && lane.allows(kPassenger));
    }
  }
  if (!entered) {
    std::string text;
    for (const std::string& id : junctions) {
      text += (text.empty() ? "" : ",") + id;
    }
    throw core::Error(net.file.string() + ": no lane for cars enters the area " + text);
  }
  return fastest;
}

}  // namespace crossplan::road
