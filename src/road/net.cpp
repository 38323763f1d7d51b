#include "crossplan/road/net.hpp"

#include <pugixml.hpp>

#include <cmath>
#include <sstream>

#include "crossplan/core/error.hpp"
#include "crossplan/core/file.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::road {
namespace {

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    words.push_back(word);
  }
  return words;
}

// Net coordinates beyond this (m) are corrupt (even unshifted UTM stays below 1e7 m).
constexpr double kMaxCoordinateM = 1e8;

// Every junction's <request> rows cover its links: SUMO refuses a net where they do not, and a
// missing bit would silently read as "no conflict". Throws core::Error naming junction and file.
void check_requests(const Net& net) {
  for (const Junction& junction : net.junctions) {
    if (junction.requests.empty()) {
      continue;
    }
    const std::size_t links = junction.links.size();
    bool short_row = junction.requests.size() < links;
    for (const Request& request : junction.requests) {
      short_row = short_row || request.response.size() < links || request.foes.size() < links;
    }
    if (short_row) {
      throw core::Error(net.file.string() + ": <junction " + junction.id + ">: its " +
                        std::to_string(junction.requests.size()) +
                        " <request> rows do not all have a response and foes bit for each of its " +
                        std::to_string(links) + " links (SUMO rejects this net too)");
    }
  }
}

class Reader {
 public:
  explicit Reader(const std::filesystem::path& file) : file_(file) {}

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const {
    std::string id = node.attribute("id").as_string();
    if (id.empty() && node.attribute("from")) {
      id =
          std::string(node.attribute("from").as_string()) + "->" + node.attribute("to").as_string();
    }
    throw core::Error(file_.string() + ": <" + node.name() + (id.empty() ? "" : " " + id) +
                      ">: " + what);
  }

  std::string required(const pugi::xml_node& node, const char* attribute) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a || std::string(a.as_string()).empty()) {
      fail(node, std::string("missing attribute '") + attribute + "'");
    }
    return a.as_string();
  }

  double number(const pugi::xml_node& node, const char* attribute, double fallback,
                bool must_exist) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a) {
      if (must_exist) {
        fail(node, std::string("missing attribute '") + attribute + "'");
      }
      return fallback;
    }
    const std::string text = a.as_string();
    const std::optional<double> value = core::to_double(text);
    if (!value) {
      fail(node, std::string("attribute '") + attribute + "' = '" + text + "' is not a number");
    }
    return *value;
  }

  int integer(const pugi::xml_node& node, const char* attribute) const {
    const double value = number(node, attribute, 0.0, true);
    if (value != std::floor(value) || value < 0.0) {
      fail(node, std::string("attribute '") + attribute + "' is not a non-negative integer");
    }
    return static_cast<int>(value);
  }

  std::vector<core::Vec2> shape(const pugi::xml_node& node) const {
    std::vector<core::Vec2> points;
    for (const std::string& pair : split_words(node.attribute("shape").as_string())) {
      // "x,y" or "x,y,z" (z is ignored).
      const auto comma = pair.find(',');
      const auto second = comma == std::string::npos ? comma : pair.find(',', comma + 1);
      const std::optional<double> x =
          comma == std::string::npos ? std::nullopt : core::to_double(pair.substr(0, comma));
      const std::optional<double> y =
          comma == std::string::npos
              ? std::nullopt
              : core::to_double(pair.substr(comma + 1, second == std::string::npos
                                                           ? std::string::npos
                                                           : second - comma - 1));
      if (!x || !y) {
        fail(node, "malformed shape point '" + pair + "'");
      }
      if (std::abs(*x) > kMaxCoordinateM || std::abs(*y) > kMaxCoordinateM) {
        fail(node, "shape point '" + pair + "' is beyond +-1e8 m");
      }
      points.emplace_back(*x, *y);
    }
    return points;
  }

 private:
  std::filesystem::path file_;
};

// The classes of a space-separated list ("all" = every class; names of no class add nothing).
VClasses classes_of(const std::string& list) {
  VClasses classes = 0;
  for (const std::string& word : split_words(list)) {
    classes |= word == "all" ? kAllVClasses : vclass_bit(word);
  }
  return classes;
}

// SUMO's permissions of a lane: allow if given, else all but disallow.
VClasses allowed_classes(const pugi::xml_node& lane) {
  if (const pugi::xml_attribute allow = lane.attribute("allow")) {
    return classes_of(allow.as_string());
  }
  if (const pugi::xml_attribute disallow = lane.attribute("disallow")) {
    return kAllVClasses & ~classes_of(disallow.as_string());
  }
  return kAllVClasses;
}

}  // namespace

VClasses road_vehicle_classes() {
  VClasses excluded = 0;
  for (const char* name : {"pedestrian", "bicycle", "tram", "rail_urban", "rail", "rail_electric",
                           "rail_fast", "ship"}) {
    excluded |= vclass_bit(name);
  }
  return kAllVClasses & ~excluded;
}

std::string vclass_names(VClasses classes) {
  const VClasses road = road_vehicle_classes();
  if ((classes & road) == road) {
    return "all";
  }
  std::string names;
  for (int i = 0; i < kVClassCount; ++i) {
    if ((classes & road) >> i & 1U) {
      if (!names.empty()) {
        names += ' ';
      }
      names += kVClassNames[i];
    }
  }
  return names;
}

const Lane& Net::lane(const std::string& id) const {
  const auto it = lane_index.find(id);
  if (it == lane_index.end()) {
    throw core::Error(file.string() + ": unknown lane '" + id + "'");
  }
  return lanes[static_cast<size_t>(it->second)];
}

const Edge& Net::edge(const std::string& id) const {
  const auto it = edge_index.find(id);
  if (it == edge_index.end()) {
    throw core::Error(file.string() + ": unknown edge '" + id + "'");
  }
  return edges[static_cast<size_t>(it->second)];
}

const Junction& Net::junction(const std::string& id) const {
  const auto it = junction_index.find(id);
  if (it == junction_index.end()) {
    throw core::Error(file.string() + ": unknown junction '" + id + "'");
  }
  return junctions[static_cast<size_t>(it->second)];
}

const Lane& Net::from_lane(const Connection& c) const {
  return lanes[static_cast<size_t>(edge(c.from_edge).lanes.at(static_cast<size_t>(c.from_lane)))];
}

const Lane& Net::to_lane(const Connection& c) const {
  return lanes[static_cast<size_t>(edge(c.to_edge).lanes.at(static_cast<size_t>(c.to_lane)))];
}

const Roundabout* Net::roundabout_of(const std::string& junction_id) const {
  for (const Roundabout& r : roundabouts) {
    for (const std::string& node : r.nodes) {
      if (node == junction_id) {
        return &r;
      }
    }
  }
  return nullptr;
}

Net read_net(const std::filesystem::path& file) {
  core::require_readable_file(file, "net file");  // says what the path is instead
  pugi::xml_document doc;
  const std::string text = core::read_file(file);  // plain or gzipped
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
  if (!parsed) {
    throw core::Error(file.string() + ": malformed XML at byte " + std::to_string(parsed.offset) +
                      ": " + parsed.description());
  }
  const pugi::xml_node root = doc.child("net");
  if (!root) {
    throw core::Error(file.string() + ": not a SUMO network (no <net> root element)");
  }
  const Reader reader(file);
  Net net;
  net.file = file;

  for (const pugi::xml_node& e : root.children("edge")) {
    Edge edge;
    edge.id = reader.required(e, "id");
    edge.function = e.attribute("function").as_string();
    if (edge.is_normal()) {
      edge.from = reader.required(e, "from");
      edge.to = reader.required(e, "to");
    }
    if (net.edge_index.contains(edge.id)) {
      reader.fail(e, "duplicate edge id");
    }
    for (const pugi::xml_node& l : e.children("lane")) {
      Lane lane;
      lane.id = reader.required(l, "id");
      lane.edge = edge.id;
      lane.index = reader.integer(l, "index");
      lane.speed_mps = reader.number(l, "speed", 0.0, true);
      lane.length_m = reader.number(l, "length", 0.0, true);
      lane.width_m = reader.number(l, "width", 3.2, false);
      lane.shape = reader.shape(l);
      lane.allowed = allowed_classes(l);
      if (lane.shape.size() < 2) {
        reader.fail(l, "shape needs >= 2 points");
      }
      if (net.lane_index.contains(lane.id)) {
        reader.fail(l, "duplicate lane id");
      }
      net.lane_index[lane.id] = static_cast<int>(net.lanes.size());
      edge.lanes.push_back(static_cast<int>(net.lanes.size()));
      net.lanes.push_back(std::move(lane));
    }
    net.edge_index[edge.id] = static_cast<int>(net.edges.size());
    net.edges.push_back(std::move(edge));
  }

  for (const pugi::xml_node& j : root.children("junction")) {
    Junction junction;
    junction.id = reader.required(j, "id");
    junction.type = j.attribute("type").as_string();
    junction.position = {reader.number(j, "x", 0.0, false), reader.number(j, "y", 0.0, false)};
    junction.inc_lanes = split_words(j.attribute("incLanes").as_string());
    junction.int_lanes = split_words(j.attribute("intLanes").as_string());
    for (const pugi::xml_node& r : j.children("request")) {
      const int index = reader.integer(r, "index");
      if (index != static_cast<int>(junction.requests.size())) {
        reader.fail(j, "<request> indices must run 0, 1, ... in order");
      }
      Request request;
      request.response = r.attribute("response").as_string();
      request.foes = r.attribute("foes").as_string();
      request.cont = r.attribute("cont").as_bool();
      for (const std::string* bits : {&request.response, &request.foes}) {
        if (bits->find_first_not_of("01") != std::string::npos) {
          reader.fail(j, "<request index=" + std::to_string(index) + "> has a malformed bitstring");
        }
      }
      junction.requests.push_back(std::move(request));
    }
    if (net.junction_index.contains(junction.id)) {
      reader.fail(j, "duplicate junction id");
    }
    net.junction_index[junction.id] = static_cast<int>(net.junctions.size());
    net.junctions.push_back(std::move(junction));
  }

  for (const pugi::xml_node& r : root.children("roundabout")) {
    Roundabout roundabout;
    roundabout.nodes = split_words(r.attribute("nodes").as_string());
    roundabout.edges = split_words(r.attribute("edges").as_string());
    for (const std::string& node : roundabout.nodes) {
      if (!net.junction_index.contains(node)) {
        reader.fail(r, "unknown node '" + node + "'");
      }
    }
    net.roundabouts.push_back(std::move(roundabout));
  }

  net.lane_connections.assign(net.lanes.size(), {});
  for (const pugi::xml_node& c : root.children("connection")) {
    Connection connection;
    connection.from_edge = reader.required(c, "from");
    connection.to_edge = reader.required(c, "to");
    connection.from_lane = reader.integer(c, "fromLane");
    connection.to_lane = reader.integer(c, "toLane");
    connection.via = c.attribute("via").as_string();
    const std::string dir = c.attribute("dir").as_string();
    const std::string state = c.attribute("state").as_string();
    connection.dir = dir.empty() ? 's' : dir[0];
    connection.state = state.empty() ? 'M' : state[0];
    connection.visibility_m = c.attribute("visibility").as_double(Connection::kDefaultVisibility_m);
    if (!(connection.visibility_m >= 0.0) || !std::isfinite(connection.visibility_m)) {
      reader.fail(c, "visibility must be a number >= 0");
    }
    const auto from = net.edge_index.find(connection.from_edge);
    const auto to = net.edge_index.find(connection.to_edge);
    if (from == net.edge_index.end() || to == net.edge_index.end()) {
      reader.fail(c, "unknown edge");
    }
    const Edge& from_edge = net.edges[static_cast<size_t>(from->second)];
    const Edge& to_edge = net.edges[static_cast<size_t>(to->second)];
    if (connection.from_lane >= static_cast<int>(from_edge.lanes.size()) ||
        connection.to_lane >= static_cast<int>(to_edge.lanes.size())) {
      reader.fail(c, "lane index out of range");
    }
    if (!connection.via.empty() && !net.lane_index.contains(connection.via)) {
      reader.fail(c, "unknown via lane '" + connection.via + "'");
    }
    if (from_edge.is_normal()) {
      connection.junction = from_edge.to;
    }
    const int from_lane = from_edge.lanes[static_cast<size_t>(connection.from_lane)];
    net.lane_connections[static_cast<size_t>(from_lane)].push_back(
        static_cast<int>(net.connections.size()));
    net.connections.push_back(std::move(connection));
  }

  // Link indices: SUMO numbers a junction's links by its incLanes order, and per lane in the
  // order of the lane's connections (rightmost direction first, as written in the file). Links to
  // walking areas and crossings are not part of the vehicle <request> rows.
  for (Junction& junction : net.junctions) {
    for (const std::string& lane_id : junction.inc_lanes) {
      const auto it = net.lane_index.find(lane_id);
      if (it == net.lane_index.end()) {
        continue;
      }
      for (const int c : net.lane_connections[static_cast<size_t>(it->second)]) {
        Connection& connection = net.connections[static_cast<size_t>(c)];
        if (!net.edge(connection.to_edge).is_normal() || connection.junction != junction.id) {
          continue;
        }
        connection.link_index = static_cast<int>(junction.links.size());
        junction.links.push_back(c);
      }
    }
  }
  check_requests(net);
  return net;
}

}  // namespace crossplan::road
