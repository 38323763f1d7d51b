#include "checks.hpp"

#include <algorithm>
#include <cmath>

namespace crossplan::road::testing {

std::string connection_gap(const Net& net, const RoadPath& path) {
  for (size_t k = 0; k + 1 < path.lanes.size(); ++k) {
    const int from = net.lane_index.at(path.lanes[k]);
    bool joined = false;
    for (const int c : net.lane_connections[static_cast<size_t>(from)]) {
      const Connection& connection = net.connections[static_cast<size_t>(c)];
      if (connection.via == path.lanes[k + 1] ||
          (connection.via.empty() && net.to_lane(connection).id == path.lanes[k + 1])) {
        joined = true;
      }
    }
    if (!joined) {
      return path.id + ": no connection " + path.lanes[k] + " -> " + path.lanes[k + 1];
    }
  }
  return "";
}

double relative_length_error(const Net& net, const RoadPath& path, double run_in_m,
                             double run_out_m) {
  double expected = 0.0;
  for (size_t k = 0; k < path.lanes.size(); ++k) {
    const Lane& lane = net.lane(path.lanes[k]);
    double length = 0.0;
    for (size_t i = 1; i < lane.shape.size(); ++i) {
      length += (lane.shape[i] - lane.shape[i - 1]).norm();
    }
    if (k == 0) {
      expected += std::min(length, run_in_m);
    } else if (k + 1 == path.lanes.size() && path.leaves_area) {
      expected += std::min(length, run_out_m);
    } else {
      expected += length;
    }
  }
  return std::abs(path.centreline.length() - expected) / expected;
}

Crossing closest_approach(const RoadPath& a, double a_from, double a_to, const RoadPath& b,
                          double b_from, double b_to) {
  Crossing best{0.0, 0.0, 1e300};
  for (double s = a_from; s <= a_to; s += 0.05) {
    const core::Vec2 pa = a.centreline.position(s);
    for (double t = b_from; t <= b_to; t += 0.05) {
      const double d = (pa - b.centreline.position(t)).norm();
      if (d < best.distance_m) {
        best = {s, t, d};
      }
    }
  }
  return best;
}

}  // namespace crossplan::road::testing
