#pragma once
// A SUMO .net.xml as plain data (the parts crossplan needs): edges and lanes with shapes, internal
// (via) lanes, connections with dir/state and link index, junctions with their <request> bits,
// <roundabout>s. Read with read_net(); immutable afterwards. Coordinates: the net's (already
// offset) coordinates, metres.

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "crossplan/core/vec2.hpp"
#include "crossplan/road/vclass.hpp"

namespace crossplan::road {

struct Lane {
  std::string id;    // e.g. "E1_0", internal ":J_3_0"
  std::string edge;  // id of the edge it belongs to
  int index = 0;     // 0 = rightmost
  double speed_mps = 0.0;
  double length_m = 0.0;  // SUMO's length attribute
  double width_m = 3.2;   // SUMO's default when the attribute is absent
  std::vector<core::Vec2> shape;
  VClasses allowed = kAllVClasses;  // from allow/disallow ("all" when neither is given)
  bool allows(VClasses classes) const { return (allowed & classes) != 0; }
};

struct Edge {
  std::string id;
  std::string from;        // junction id ("" for internal edges)
  std::string to;          // junction id ("" for internal edges)
  std::string function;    // "" (normal), "internal", "walkingarea", "crossing", "connector"
  std::vector<int> lanes;  // indices into Net::lanes, in file order (= by lane index)
  bool is_normal() const { return function.empty() || function == "normal"; }
};

struct Connection {
  std::string from_edge;
  std::string to_edge;
  int from_lane = 0;  // lane index on from_edge
  int to_lane = 0;    // lane index on to_edge
  std::string via;    // first internal lane id, "" when the net has no internal links
  char dir = 's';     // s t l r L R (straight, turnaround, left, right, partially left/right)
  char state = 'M';   // M major, m minor, = equal, s stop, w allway stop, Z zipper, - dead end, ...
  // From where before the link a driver who must yield sees whether foes come (m; the attribute
  // `visibility`, SUMO's default 4.5 m when absent).
  double visibility_m = kDefaultVisibility_m;
  static constexpr double kDefaultVisibility_m = 4.5;
  // SUMO's MSLink::havePriority: upper-case states (M, O, G, ...) have the right of way.
  bool has_priority() const { return state >= 'A' && state <= 'Z'; }
  // For connections leaving a normal lane: the junction (from_edge's `to`) and the link index
  // into its <request> rows; "" / -1 for connections leaving internal lanes.
  std::string junction;
  int link_index = -1;
};

struct Request {
  std::string response;  // as in the file: the rightmost character is link 0
  std::string foes;
  bool cont = false;
  // Bit of link `link` in `bits` (read right to left); false when out of range.
  static bool bit(const std::string& bits, int link) {
    const int n = static_cast<int>(bits.size());
    return link >= 0 && link < n && bits[static_cast<size_t>(n - 1 - link)] == '1';
  }
};

struct Junction {
  std::string id;
  std::string
      type;  // priority, right_before_left, allway_stop, traffic_light, dead_end, internal, ...
  core::Vec2 position = core::Vec2::Zero();
  std::vector<std::string> inc_lanes;
  std::vector<std::string> int_lanes;
  std::vector<Request> requests;  // by link index
  std::vector<int> links;         // indices into Net::connections, by link index
};

struct Roundabout {
  std::vector<std::string> nodes;
  std::vector<std::string> edges;
};

struct Net {
  std::filesystem::path file;
  std::vector<Lane> lanes;
  std::vector<Edge> edges;
  std::vector<Junction> junctions;
  std::vector<Connection> connections;
  std::vector<Roundabout> roundabouts;
  std::unordered_map<std::string, int> lane_index;
  std::unordered_map<std::string, int> edge_index;
  std::unordered_map<std::string, int> junction_index;
  // Outgoing connections of each lane (indices into connections), in file order.
  std::vector<std::vector<int>> lane_connections;

  // Lookups that throw core::Error naming the unknown id (and the file).
  const Lane& lane(const std::string& id) const;
  const Edge& edge(const std::string& id) const;
  const Junction& junction(const std::string& id) const;
  bool has_lane(const std::string& id) const { return lane_index.contains(id); }
  bool has_edge(const std::string& id) const { return edge_index.contains(id); }
  bool has_junction(const std::string& id) const { return junction_index.contains(id); }
  // The lane a connection leaves / reaches.
  const Lane& from_lane(const Connection& c) const;
  const Lane& to_lane(const Connection& c) const;
  // The roundabout that has this junction as a node, or nullptr.
  const Roundabout* roundabout_of(const std::string& junction_id) const;
};

// Reads a .net.xml. Throws core::Error naming the file for a missing or malformed file, or a
// malformed element (the element and attribute at fault).
Net read_net(const std::filesystem::path& file);

}  // namespace crossplan::road
