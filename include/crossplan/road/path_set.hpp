#pragma once
// The set of paths through an intersection area and how they interact (paper § Topology
// Discretization; DESIGN.md § road). Built from a SUMO .net.xml by road::build_path_set, or by
// hand in tests. Plain data: the model reads it, nothing mutates it after construction.

#include <string>
#include <string_view>
#include <vector>

#include "crossplan/geometry/path.hpp"
#include "crossplan/road/vclass.hpp"

namespace crossplan::road {

// One way through the area without lane changes: incoming lane tail + internal lanes (and, in a
// multi-node area such as a roundabout, the lanes between its nodes) + outgoing lane head.
// A lane entering the area from which no lane sequence leaves it without a lane change (the
// inner lane of a multi-lane ring, whose exits are all from the outer lane) still has its paths:
// they end inside the area, on the last lane before the sequence would repeat one or has no
// connection on (leaves_area = false); SUMO's drivers change lanes somewhere along them. The
// vehicles on such lanes are then where the model puts them, not 3 m over on a neighbour's path.
struct RoadPath {
  std::string id;                  // unique in the set, e.g. "E2_0>E5_0" (entry lane > exit lane)
  std::string from_edge;           // edge entering the area
  std::string to_edge;             // edge leaving the area
  std::vector<std::string> lanes;  // SUMO lane ids in driving order (internal lanes start with ':')
  geometry::Path centreline;       // arc length p = 0 at the start of the run-in
  double speed_limit_mps = 0.0;    // the lowest lane speed along the path inside the area
  double area_entry_m = 0.0;       // arc length where the path enters the area (first junction)
  double area_exit_m = 0.0;        // arc length where it leaves the area (last junction)
  // Arc length where each of `lanes` begins on the centreline (same size as lanes; the first is
  // 0). A position on lane k is lane_start_m[k] + its offset along that lane's shape.
  std::vector<double> lane_start_m;
  // Speed limit of each of `lanes` (m/s, same size as lanes; SUMO's internal lanes carry
  // netconvert's turn speeds). Empty in hand-built sets: speed_limit_mps then holds everywhere.
  std::vector<double> lane_speed_mps;
  // false: the path ends inside the area (see above; to_edge is then an area edge, area_exit_m
  // the path's end). No ego path is one of these.
  bool leaves_area = true;
  // The vehicle classes allowed on every lane of the path (road_vehicle_classes() at most): a
  // bus-only entry lane has paths of its own, for buses; the ego's path allows passenger cars.
  VClasses vclasses = kAllVClasses;
  // The links along the path whose connection must yield (not SUMO's havePriority: state m, =,
  // s, w, ...), in driving order: where the link begins on the centreline (the start of its first
  // internal lane) and its visibility distance. SUMO's drivers approach such a link no faster
  // than lets them stop at it, until they are within the visibility distance (then they see
  // whether a foe comes). Empty in hand-built sets.
  struct MinorLink {
    double at_m = 0.0;
    double visibility_m = 0.0;
  };
  std::vector<MinorLink> minor_links = {};
};

// Where the SUMO junction that `path` is in at arc length p_m begins: the start of the run of
// consecutive internal lanes (ids starting with ':') containing p_m. p_m itself when p_m is on a
// normal lane or the path has no lane list (hand-built sets). Defined in road/junction_entry.cpp.
double junction_entry_m(const RoadPath& path, double p_m);
// Where a SUMO driver on `path` waits for a foe whose conflict begins at arc length p_m: the start
// of the internal lane containing p_m (the junction's stop line, or an internal junction such as
// a major-road left turn's waiting point inside the junction). p_m itself when p_m is on a normal
// lane or the path has no lane list. Defined in road/junction_entry.cpp.
double link_stop_m(const RoadPath& path, double p_m);

enum class ConflictKind {
  kCross,  // the paths cross: a zone both occupy briefly, then they diverge again
  kMerge,  // the paths join and continue on common lanes (zone = the merge area + common part)
  kShare,  // the paths start on common lanes and split later (zone = the common part)
};

// Who must yield in a conflict zone (from SUMO's <request> bits / connection state).
enum class Priority {
  kA,     // path a has priority, b yields
  kB,     // path b has priority, a yields
  kNone,  // neither (shared lanes: order on the lane decides; or equal rank)
};

// A zone two paths both occupy, as arc-length intervals on each: [a_from_m, a_to_m] on path a
// and [b_from_m, b_to_m] on path b. Indices into PathSet::paths, a < b. The intervals are where
// the lane polygons overlap (vehicle extents not included). For kShare (both from 0) and kMerge
// the far ends are the same place on both paths: on the common lanes, p_b = p_a + (b_to_m -
// a_to_m).
struct Conflict {
  int a = 0;
  int b = 0;
  ConflictKind kind = ConflictKind::kCross;
  double a_from_m = 0.0;
  double a_to_m = 0.0;
  double b_from_m = 0.0;
  double b_to_m = 0.0;
  Priority priority = Priority::kNone;
};

struct PathSet {
  std::vector<std::string> junctions;  // the area: SUMO junction ids
  std::vector<RoadPath> paths;
  std::vector<Conflict> conflicts;
  // q(μ), one per path (paper § Observation Model): the prior weight of path μ among paths that
  // overlap where a vehicle is observed. Definition and derivation: road/overlap.hpp.
  std::vector<double> overlap_coefficient;

  // Index of the path with this id, or -1.
  int index_of(std::string_view id) const {
    for (size_t i = 0; i < paths.size(); ++i) {
      if (paths[i].id == id) {
        return static_cast<int>(i);
      }
    }
    return -1;
  }
};

}  // namespace crossplan::road
