#include <set>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"

namespace crossplan::road {
namespace {

// Must a vehicle taking this connection yield to other vehicles there? Only the junction's
// vehicle links count (indices below junction.links.size()); a pedestrian crossing's links come
// after them in the <request> rows, and a turn that only yields to pedestrians is no area.
bool yields_to_vehicles(const Junction& junction, const Connection& connection) {
  if (connection.link_index < 0 ||
      connection.link_index >= static_cast<int>(junction.requests.size())) {
    return false;
  }
  const Request& request = junction.requests[static_cast<size_t>(connection.link_index)];
  // A stop sign (s) or all-way stop (w) makes every vehicle foe count; otherwise the response
  // bits say whom it yields to (state m alone may come from a crossing's pedestrians).
  const bool stop = connection.state == 's' || connection.state == 'w';
  for (int k = 0; k < static_cast<int>(junction.links.size()); ++k) {
    if (Request::bit(request.response, k) || (stop && Request::bit(request.foes, k))) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool signalized(const Junction& junction) {
  const std::string& type = junction.type;
  return type.rfind("traffic_light", 0) == 0 || type == "rail_signal" || type == "rail_crossing";
}

std::vector<std::string> route_junctions(const Net& net,
                                         const std::vector<std::string>& route_edges) {
  std::vector<std::string> junctions;
  for (size_t i = 0; i + 1 < route_edges.size(); ++i) {
    if (!net.has_edge(route_edges[i])) {
      throw core::Error(net.file.string() + ": route edge '" + route_edges[i] +
                        "' is not in the net");
    }
    junctions.push_back(net.edge(route_edges[i]).to);
  }
  return junctions;
}

std::vector<std::string> default_area(const Net& net, const std::vector<std::string>& route_edges) {
  for (const std::string& id : route_edges) {
    if (!net.has_edge(id)) {
      throw core::Error(net.file.string() + ": route edge '" + id + "' is not in the net");
    }
  }
  std::string crossed;  // "J (type), ..." for the error below
  for (size_t i = 0; i + 1 < route_edges.size(); ++i) {
    const Edge& from = net.edge(route_edges[i]);
    const std::string& to = route_edges[i + 1];
    const Junction& junction = net.junction(from.to);
    bool connected = false;
    bool yields = false;
    for (const int lane : from.lanes) {
      for (const int c : net.lane_connections[static_cast<size_t>(lane)]) {
        const Connection& connection = net.connections[static_cast<size_t>(c)];
        if (connection.to_edge != to) {
          continue;
        }
        connected = true;
        yields = yields || (!signalized(junction) && yields_to_vehicles(junction, connection));
      }
    }
    if (!connected) {
      throw core::Error(net.file.string() + ": no connection from route edge '" + from.id +
                        "' to '" + to + "'");
    }
    if (yields) {
      if (const Roundabout* roundabout = net.roundabout_of(junction.id)) {
        return roundabout->nodes;
      }
      return {junction.id};
    }
    crossed += (crossed.empty() ? "" : ", ") + junction.id + " (" + junction.type + ")";
  }
  throw core::Error(net.file.string() +
                    ": no unsignalized junction where the route must yield to other vehicles; "
                    "it crosses " +
                    (crossed.empty() ? std::string("no junction") : crossed));
}

}  // namespace crossplan::road
