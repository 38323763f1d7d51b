#include "crossplan/road/build.hpp"

#include <algorithm>
#include <set>
#include <unordered_set>

#include "built_path.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/road/overlap.hpp"

namespace crossplan::road {
namespace {

using core::Vec2;
using detail::BuiltPath;
using detail::LanePiece;
using detail::PathLink;

constexpr double kJoinTolerance_m = 0.01;  // consecutive shape points closer than this merge

double polyline_length(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    length += (points[i] - points[i - 1]).norm();
  }
  return length;
}

// The part of a polyline between arc lengths from_m and to_m (0 <= from <= to <= length).
std::vector<Vec2> cut(const std::vector<Vec2>& points, double from_m, double to_m) {
  std::vector<Vec2> out;
  double start = 0.0;
  for (size_t i = 1; i < points.size(); ++i) {
    const double length = (points[i] - points[i - 1]).norm();
    const double end = start + length;
    if (end >= from_m && start <= to_m && length > 0.0) {
      const double f0 = std::clamp((from_m - start) / length, 0.0, 1.0);
      const double f1 = std::clamp((to_m - start) / length, 0.0, 1.0);
      const Vec2 a = points[i - 1] + f0 * (points[i] - points[i - 1]);
      const Vec2 b = points[i - 1] + f1 * (points[i] - points[i - 1]);
      if (out.empty() || (out.back() - a).norm() > 1e-9) {
        out.push_back(a);
      }
      out.push_back(b);
    }
    start = end;
  }
  return out;
}

struct Builder {
  const Net& net;
  const BuildOptions& options;
  std::unordered_set<std::string> area;
  std::vector<BuiltPath> paths;

  bool in_area(const std::string& junction) const { return area.contains(junction); }

  // Internal lanes of a connection, in driving order (via, then the via's own via, ...).
  std::vector<int> via_chain(const Connection& connection) const {
    std::vector<int> chain;
    std::string via = connection.via;
    while (!via.empty()) {
      const int lane = net.lane_index.at(via);
      if (std::find(chain.begin(), chain.end(), lane) != chain.end()) {
        throw core::Error(net.file.string() + ": internal lanes of " + connection.from_edge + "->" +
                          connection.to_edge + " form a loop");
      }
      chain.push_back(lane);
      std::string next;
      for (const int c : net.lane_connections[static_cast<size_t>(lane)]) {
        const Connection& inner = net.connections[static_cast<size_t>(c)];
        if (inner.to_edge == connection.to_edge && inner.to_lane == connection.to_lane) {
          next = inner.via;
          break;
        }
      }
      via = next;
    }
    return chain;
  }

  // Extends the lane sequence `lanes`, which the vehicle classes `classes` may all drive, by every
  // connection on to a lane some of them may use, emitting a path where it leaves the area. With
  // dead_ends (the sequence's entry lane has no path that leaves the area) a sequence that cannot
  // go on is emitted too, as a path ending inside the area.
  void search(std::vector<int>& lanes, std::vector<PathLink>& links, VClasses classes,
              bool dead_ends = false) {
    bool went_on = false;
    const Lane& last = net.lanes[static_cast<size_t>(lanes.back())];
    const std::string& junction = net.edge(last.edge).to;
    for (const int c : net.lane_connections[static_cast<size_t>(lanes.back())]) {
      const Connection& connection = net.connections[static_cast<size_t>(c)];
      if (connection.junction != junction || connection.state == '-') {
        continue;
      }
      const Edge& to_edge = net.edge(connection.to_edge);
      if (!to_edge.is_normal()) {
        continue;
      }
      const int target = to_edge.lanes[static_cast<size_t>(connection.to_lane)];
      const Lane& target_lane = net.lanes[static_cast<size_t>(target)];
      const VClasses through = classes & target_lane.allowed;
      if (through == 0 || std::find(lanes.begin(), lanes.end(), target) != lanes.end()) {
        continue;  // not for these classes, or not a simple path
      }
      const std::vector<int> chain = via_chain(connection);
      const size_t mark = lanes.size();
      PathLink link;
      link.connection = c;
      link.junction = junction;
      link.link_index = connection.link_index;
      link.first_lane = mark;
      lanes.insert(lanes.end(), chain.begin(), chain.end());
      link.last_lane = lanes.size() - 1;
      lanes.push_back(target);
      links.push_back(link);
      went_on = true;
      if (in_area(to_edge.to)) {
        search(lanes, links, through, dead_ends);  // a lane between two area junctions (a ring)
      } else {
        emit(lanes, links, through, true);
      }
      links.pop_back();
      lanes.resize(mark);
    }
    if (dead_ends && !went_on && lanes.size() > 1) {
      emit(lanes, links, classes, false);
    }
  }

  void emit(const std::vector<int>& lanes, const std::vector<PathLink>& links, VClasses classes,
            bool leaves_area) {
    std::vector<LanePiece> pieces;
    std::vector<size_t> first_vertex;  // index into polyline of each piece's first point
    std::vector<Vec2> polyline;
    for (size_t k = 0; k < lanes.size(); ++k) {
      const Lane& lane = net.lanes[static_cast<size_t>(lanes[k])];
      const double length = polyline_length(lane.shape);
      LanePiece piece;
      piece.lane = lanes[k];
      piece.shape_from_m = 0.0;
      piece.shape_to_m = length;
      if (k == 0) {
        piece.shape_from_m = std::max(0.0, length - options.run_in_m);
      } else if (k + 1 == lanes.size() && leaves_area) {
        piece.shape_to_m = std::min(length, options.run_out_m);
      }
      std::vector<Vec2> part = cut(lane.shape, piece.shape_from_m, piece.shape_to_m);
      if (part.empty()) {
        part.push_back(lane.shape.front());  // a degenerate (zero-length) lane shape
      }
      // The piece starts at the joint (the previous piece's last point) when they coincide.
      const bool joined =
          !polyline.empty() && (part.front() - polyline.back()).norm() <= kJoinTolerance_m;
      first_vertex.push_back(joined ? polyline.size() - 1 : polyline.size());
      for (const Vec2& point : part) {
        if (!polyline.empty() && (point - polyline.back()).norm() <= kJoinTolerance_m) {
          continue;
        }
        polyline.push_back(point);
      }
      pieces.push_back(piece);
    }
    const Lane& first = net.lanes[static_cast<size_t>(lanes.front())];
    const Lane& last = net.lanes[static_cast<size_t>(lanes.back())];
    if (geometry::is_degenerate(polyline)) {
      std::string names;
      for (const int lane : lanes) {
        names += (names.empty() ? "" : ", ") + net.lanes[static_cast<size_t>(lane)].id;
      }
      throw core::Error(net.file.string() + ": the path over lanes " + names +
                        " has no length (their shapes are all one point)");
    }
    BuiltPath built{RoadPath{.id = first.id + ">" + last.id,
                             .from_edge = first.edge,
                             .to_edge = last.edge,
                             .lanes = {},
                             .centreline = geometry::Path(polyline),
                             .speed_limit_mps = 0.0,
                             .area_entry_m = 0.0,
                             .area_exit_m = 0.0,
                             .lane_start_m = {},
                             .lane_speed_mps = {},
                             .leaves_area = leaves_area,
                             .vclasses = classes,
                             .minor_links = {}},
                    {},
                    links};
    // Lane boundaries on the spline: the arc length of each piece's first vertex.
    const std::vector<double>& vertex_p = built.road.centreline.vertex_p_m();
    CROSSPLAN_ASSERT(vertex_p.size() == polyline.size(), "path vertices were dropped");
    for (size_t k = 0; k < pieces.size(); ++k) {
      pieces[k].from_m = k == 0 ? 0.0 : vertex_p[first_vertex[k]];
      pieces[k].to_m =
          k + 1 < pieces.size() ? vertex_p[first_vertex[k + 1]] : built.road.centreline.length();
      built.road.lane_start_m.push_back(pieces[k].from_m);
      built.road.lanes.push_back(net.lanes[static_cast<size_t>(pieces[k].lane)].id);
      built.road.lane_speed_mps.push_back(net.lanes[static_cast<size_t>(pieces[k].lane)].speed_mps);
    }
    for (const PathLink& link : links) {
      const Connection& connection = net.connections[static_cast<size_t>(link.connection)];
      if (!connection.has_priority()) {
        built.road.minor_links.push_back(
            {built.road.lane_start_m[link.first_lane], connection.visibility_m});
      }
    }
    built.pieces = std::move(pieces);
    built.road.area_entry_m = built.pieces[1].from_m;
    built.road.area_exit_m =
        leaves_area ? built.pieces.back().from_m : built.road.centreline.length();
    double speed = 1e300;
    const size_t inside = leaves_area ? lanes.size() - 1 : lanes.size();  // lanes in the area
    for (size_t k = 1; k < inside; ++k) {
      speed = std::min(speed, net.lanes[static_cast<size_t>(lanes[k])].speed_mps);
    }
    if (lanes.size() == 2) {
      speed = std::min(first.speed_mps, last.speed_mps);
    }
    built.road.speed_limit_mps = speed;
    paths.push_back(std::move(built));
  }
};

}  // namespace

PathSet build_path_set(const Net& net, const std::vector<std::string>& junctions,
                       const BuildOptions& options) {
  if (junctions.empty()) {
    throw core::Error(net.file.string() + ": the area has no junctions");
  }
  if (!(options.run_in_m > 0.0) || !(options.run_out_m > 0.0)) {
    throw core::Error("build_path_set: run_in_m and run_out_m must be > 0");
  }
  Builder builder{net, options, {}, {}};
  for (const std::string& id : junctions) {
    const Junction& junction = net.junction(id);  // throws for an unknown id
    if (junction.type == "internal") {
      throw core::Error(net.file.string() + ": '" + id +
                        "' is an internal junction, not an intersection");
    }
    builder.area.insert(id);
  }
  const VClasses road = road_vehicle_classes();
  std::vector<int> entries;
  bool car_enters = false;
  for (const Edge& edge : net.edges) {
    if (!edge.is_normal() || !builder.in_area(edge.to) || builder.in_area(edge.from)) {
      continue;
    }
    for (const int lane : edge.lanes) {
      if (net.lanes[static_cast<size_t>(lane)].allows(road)) {
        entries.push_back(lane);
        car_enters = car_enters || net.lanes[static_cast<size_t>(lane)].allows(kPassenger);
      }
    }
  }
  std::string area_text;
  for (const std::string& id : junctions) {
    area_text += (area_text.empty() ? "" : ",") + id;
  }
  if (!car_enters) {
    throw core::Error(net.file.string() + ": no lane for cars enters the area " + area_text);
  }
  for (const int entry : entries) {
    std::vector<int> lanes{entry};
    std::vector<PathLink> links;
    const VClasses classes = net.lanes[static_cast<size_t>(entry)].allowed & road;
    const size_t before = builder.paths.size();
    builder.search(lanes, links, classes);
    if (builder.paths.size() == before) {
      builder.search(lanes, links, classes, true);  // no way out without a lane change (RoadPath)
    }
  }
  if (builder.paths.empty()) {
    throw core::Error(net.file.string() + ": no path leads through the area " + area_text);
  }
  // Unique ids (two ways between the same lanes get #2, #3, ...).
  std::set<std::string> seen;
  for (BuiltPath& built : builder.paths) {
    const std::string base = built.road.id;
    for (int n = 2; seen.contains(built.road.id); ++n) {
      built.road.id = base + "#" + std::to_string(n);
    }
    seen.insert(built.road.id);
  }

  PathSet set;
  set.junctions = junctions;
  set.conflicts = detail::find_conflicts(net, builder.paths);
  for (BuiltPath& built : builder.paths) {
    set.paths.push_back(std::move(built.road));
  }
  set.overlap_coefficient = overlap_coefficients(set.paths);
  return set;
}

std::vector<double> overlap_coefficients(const std::vector<RoadPath>& paths) {
  std::vector<double> q;
  q.reserve(paths.size());
  for (const RoadPath& path : paths) {
    CROSSPLAN_ASSERT(!path.lanes.empty(), "path " + path.id + " has no lanes");
    const auto same_start = std::count_if(paths.begin(), paths.end(), [&](const RoadPath& other) {
      return !other.lanes.empty() && other.lanes.front() == path.lanes.front();
    });
    q.push_back(1.0 / static_cast<double>(same_start));
  }
  return q;
}

}  // namespace crossplan::road
