#include <set>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"

namespace crossplan::road {
namespace {

bool signalized(const std::string& type) {
  return type.rfind("traffic_light", 0) == 0 || type == "rail_signal" || type == "rail_crossing";
}

bool has_any_bit(const std::string& bits) {
  return bits.find('1') != std::string::npos;
}

// Must a vehicle taking this connection yield to someone there?
bool must_yield(const Junction& junction, const Connection& connection) {
  const Request* request = nullptr;
  if (connection.link_index >= 0 &&
      connection.link_index < static_cast<int>(junction.requests.size())) {
    request = &junction.requests[static_cast<size_t>(connection.link_index)];
  }
  const bool has_foes = request != nullptr && has_any_bit(request->foes);
  const bool yields = request != nullptr && has_any_bit(request->response);
  static const std::string kMinorStates = "m=swZ";
  const bool minor_state = kMinorStates.find(connection.state) != std::string::npos;
  return has_foes && (yields || minor_state);
}

}  // namespace

std::vector<std::string> default_area(const Net& net, const std::vector<std::string>& route_edges) {
  for (const std::string& id : route_edges) {
    if (!net.has_edge(id)) {
      throw core::Error(net.file.string() + ": route edge '" + id + "' is not in the net");
    }
  }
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
        yields = yields || (!signalized(junction.type) && must_yield(junction, connection));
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
  }
  std::string route;
  for (const std::string& id : route_edges) {
    route += (route.empty() ? "" : " ") + id;
  }
  throw core::Error(net.file.string() + ": no unsignalized junction where the route must yield (" +
                    route + ")");
}

}  // namespace crossplan::road
