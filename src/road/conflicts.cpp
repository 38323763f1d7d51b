// Conflict zones between the paths of an area (DESIGN.md § road):
// - common lanes (same SUMO lane on both paths): share when both start on it, else merge;
// - lane-polygon overlap of their internal and ring lanes (lane = its centreline swept by its
//   width, shrunk by kMargin_m so that parallel lanes side by side do not count);
// tuples of overlapping intervals that touch on both paths form one zone. Share and merge zones
// end at the same place on both paths: b_to_m - a_to_m is the offset of the common lanes. Priority
// comes from the <request> row of the two links at the junction where the zone is: response bit of
// b's link set in a's row = a yields (Priority::kB), and vice versa.
#include <algorithm>
#include <map>
#include <numeric>
#include <optional>

#include "built_path.hpp"
#include "crossplan/geometry/path.hpp"

namespace crossplan::road::detail {
namespace {

using core::Vec2;

constexpr double kSampleStep_m = 0.2;
constexpr double kMargin_m = 0.1;  // lanes closer than touching by this much overlap
constexpr double kTouch_m = 1.0;   // intervals this close belong to one zone
constexpr double kEnd_m = 1e-6;

struct Interval {
  double a_from = 0.0;
  double a_to = 0.0;
  double b_from = 0.0;
  double b_to = 0.0;
};

struct Tuple {
  Interval interval;
  bool common = false;
  bool start = false;
  size_t a_lane = 0;  // index into the paths' lanes / pieces
  size_t b_lane = 0;
};

class LaneShapes {
 public:
  explicit LaneShapes(const Net& net) : net_(net) {}

  struct Entry {
    // The lane's centreline; none for a zero-length shape (all points equal), which SUMO accepts:
    // such a lane covers no length of any path, so it overlaps nothing.
    std::optional<geometry::Path> path;
    double shape_length_m = 0.0;  // polyline length (pieces use it)
    Vec2 lo;
    Vec2 hi;
    double width_m = 0.0;
  };

  const Entry& get(int lane) {
    auto it = cache_.find(lane);
    if (it == cache_.end()) {
      const Lane& l = net_.lanes[static_cast<size_t>(lane)];
      double length = 0.0;
      Vec2 lo = l.shape.front();
      Vec2 hi = lo;
      for (size_t i = 1; i < l.shape.size(); ++i) {
        length += (l.shape[i] - l.shape[i - 1]).norm();
        lo = lo.cwiseMin(l.shape[i]);
        hi = hi.cwiseMax(l.shape[i]);
      }
      std::optional<geometry::Path> path;
      if (!geometry::is_degenerate(l.shape)) {
        path.emplace(l.shape);
      }
      it = cache_.emplace(lane, Entry{std::move(path), length, lo, hi, l.width_m}).first;
    }
    return it->second;
  }

  // Overlap runs of lanes a and b as intervals of their own shape arc lengths.
  const std::vector<Interval>& overlaps(int a, int b) {
    const auto key = std::make_pair(a, b);
    auto it = overlap_cache_.find(key);
    if (it != overlap_cache_.end()) {
      return it->second;
    }
    std::vector<Interval> runs;
    const Entry& ea = get(a);
    const Entry& eb = get(b);
    const double reach = 0.5 * (ea.width_m + eb.width_m);
    const bool apart = !ea.path || !eb.path || (ea.lo.array() - reach > eb.hi.array()).any() ||
                       (eb.lo.array() - reach > ea.hi.array()).any();
    if (!apart) {
      const geometry::Path& pa = *ea.path;
      const geometry::Path& pb = *eb.path;
      const double length = pa.length();
      const int steps = std::max(1, static_cast<int>(std::ceil(length / kSampleStep_m)));
      const double half_a = std::max(0.0, 0.5 * ea.width_m - kMargin_m);
      const double half_b = 0.5 * eb.width_m - kMargin_m;
      std::optional<Interval> run;
      for (int k = 0; k <= steps; ++k) {
        const double s = length * k / steps;
        const Vec2 c = pa.position(s);
        const Vec2 t = pa.heading(s);
        const Vec2 n(-t.y(), t.x());
        bool hit = false;
        double b_lo = 1e300;
        double b_hi = -1e300;
        for (int j = -2; j <= 2; ++j) {
          const auto projection = pb.project(c + n * (0.5 * j * half_a));
          if (projection.p_m > kEnd_m && projection.p_m < pb.length() - kEnd_m &&
              projection.distance_m < half_b) {
            hit = true;
            b_lo = std::min(b_lo, projection.p_m);
            b_hi = std::max(b_hi, projection.p_m);
          }
        }
        if (hit) {
          if (!run) {
            run = Interval{s, s, b_lo, b_hi};
          }
          run->a_to = s;
          run->b_from = std::min(run->b_from, b_lo);
          run->b_to = std::max(run->b_to, b_hi);
        } else if (run) {
          runs.push_back(*run);
          run.reset();
        }
      }
      if (run) {
        runs.push_back(*run);
      }
      // From the splines' arc length to the shapes' polyline arc length.
      const double scale_a = ea.shape_length_m / pa.length();
      const double scale_b = eb.shape_length_m / pb.length();
      for (Interval& r : runs) {
        r.a_from *= scale_a;
        r.a_to *= scale_a;
        r.b_from *= scale_b;
        r.b_to *= scale_b;
      }
    }
    return overlap_cache_.emplace(key, std::move(runs)).first->second;
  }

 private:
  const Net& net_;
  std::map<int, Entry> cache_;
  std::map<std::pair<int, int>, std::vector<Interval>> overlap_cache_;
};

// Arc length on the path of a position along the lane shape of piece k.
double on_path(const BuiltPath& path, size_t k, double shape_m) {
  const LanePiece& piece = path.pieces[k];
  const double span = piece.shape_to_m - piece.shape_from_m;
  const double f = span > 0.0 ? (shape_m - piece.shape_from_m) / span : 0.0;
  return piece.from_m + std::clamp(f, 0.0, 1.0) * (piece.to_m - piece.from_m);
}

bool touches(double from0, double to0, double from1, double to1) {
  return from0 <= to1 + kTouch_m && from1 <= to0 + kTouch_m;
}

// The links of a path related to lane k: the link whose internal lanes contain k, or that leads
// onto k.
std::vector<const PathLink*> related_links(const BuiltPath& path, size_t k) {
  std::vector<const PathLink*> out;
  for (const PathLink& link : path.links) {
    if ((k >= link.first_lane && k <= link.last_lane) || k == link.last_lane + 1) {
      out.push_back(&link);
    }
  }
  return out;
}

Priority priority_at(const Net& net, const std::vector<const PathLink*>& a_links,
                     const std::vector<const PathLink*>& b_links) {
  for (const PathLink* la : a_links) {
    for (const PathLink* lb : b_links) {
      if (la->junction != lb->junction || la->connection == lb->connection) {
        continue;
      }
      const Junction& junction = net.junction(la->junction);
      const auto rows = static_cast<int>(junction.requests.size());
      if (la->link_index >= 0 && lb->link_index >= 0 && la->link_index < rows &&
          lb->link_index < rows) {
        const Request& ra = junction.requests[static_cast<size_t>(la->link_index)];
        const Request& rb = junction.requests[static_cast<size_t>(lb->link_index)];
        if (!Request::bit(ra.foes, lb->link_index) && !Request::bit(rb.foes, la->link_index)) {
          continue;
        }
        const bool a_yields = Request::bit(ra.response, lb->link_index);
        const bool b_yields = Request::bit(rb.response, la->link_index);
        if (a_yields != b_yields) {
          return a_yields ? Priority::kB : Priority::kA;
        }
        return Priority::kNone;
      }
      // No <request> rows: fall back on the connection states (major over minor).
      const auto major = [](char state) { return state == 'M'; };
      const char sa = net.connections[static_cast<size_t>(la->connection)].state;
      const char sb = net.connections[static_cast<size_t>(lb->connection)].state;
      if (major(sa) != major(sb)) {
        return major(sa) ? Priority::kA : Priority::kB;
      }
      return Priority::kNone;
    }
  }
  return Priority::kNone;
}

size_t find_root(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<Conflict> find_conflicts(const Net& net, const std::vector<BuiltPath>& paths) {
  LaneShapes shapes(net);
  std::vector<Conflict> conflicts;
  for (size_t ia = 0; ia < paths.size(); ++ia) {
    for (size_t ib = ia + 1; ib < paths.size(); ++ib) {
      const BuiltPath& a = paths[ia];
      const BuiltPath& b = paths[ib];
      std::vector<Tuple> tuples;
      const size_t na = a.pieces.size();
      const size_t nb = b.pieces.size();
      for (size_t ka = 0; ka < na; ++ka) {
        for (size_t kb = 0; kb < nb; ++kb) {
          const LanePiece& pa = a.pieces[ka];
          const LanePiece& pb = b.pieces[kb];
          if (pa.lane == pb.lane) {
            tuples.push_back(
                {{pa.from_m, pa.to_m, pb.from_m, pb.to_m}, true, ka == 0 && kb == 0, ka, kb});
            continue;
          }
          const bool interior = ka > 0 && ka + 1 < na && kb > 0 && kb + 1 < nb;
          if (!interior) {
            continue;
          }
          for (const Interval& run : shapes.overlaps(pa.lane, pb.lane)) {
            tuples.push_back({{on_path(a, ka, run.a_from), on_path(a, ka, run.a_to),
                               on_path(b, kb, run.b_from), on_path(b, kb, run.b_to)},
                              false,
                              false,
                              ka,
                              kb});
          }
        }
      }
      if (tuples.empty()) {
        continue;
      }
      std::vector<size_t> parent(tuples.size());
      std::iota(parent.begin(), parent.end(), 0);
      for (size_t i = 0; i < tuples.size(); ++i) {
        for (size_t j = i + 1; j < tuples.size(); ++j) {
          const Interval& u = tuples[i].interval;
          const Interval& v = tuples[j].interval;
          if (touches(u.a_from, u.a_to, v.a_from, v.a_to) &&
              touches(u.b_from, u.b_to, v.b_from, v.b_to)) {
            parent[find_root(parent, i)] = find_root(parent, j);
          }
        }
      }
      std::map<size_t, std::vector<size_t>> clusters;
      for (size_t i = 0; i < tuples.size(); ++i) {
        clusters[find_root(parent, i)].push_back(i);
      }
      for (const auto& [root, members] : clusters) {
        Conflict conflict;
        conflict.a = static_cast<int>(ia);
        conflict.b = static_cast<int>(ib);
        conflict.a_from_m = conflict.b_from_m = 1e300;
        conflict.a_to_m = conflict.b_to_m = -1e300;
        bool common = false;
        bool start = false;
        std::vector<const PathLink*> a_links;
        std::vector<const PathLink*> b_links;
        for (const size_t i : members) {
          const Tuple& t = tuples[i];
          conflict.a_from_m = std::min(conflict.a_from_m, t.interval.a_from);
          conflict.a_to_m = std::max(conflict.a_to_m, t.interval.a_to);
          conflict.b_from_m = std::min(conflict.b_from_m, t.interval.b_from);
          conflict.b_to_m = std::max(conflict.b_to_m, t.interval.b_to);
          common = common || t.common;
          start = start || t.start;
          for (const PathLink* link : related_links(a, t.a_lane)) {
            if (std::find(a_links.begin(), a_links.end(), link) == a_links.end()) {
              a_links.push_back(link);
            }
          }
          for (const PathLink* link : related_links(b, t.b_lane)) {
            if (std::find(b_links.begin(), b_links.end(), link) == b_links.end()) {
              b_links.push_back(link);
            }
          }
        }
        const auto by_order = [](const PathLink* x, const PathLink* y) {
          return x->first_lane < y->first_lane;
        };
        std::sort(a_links.begin(), a_links.end(), by_order);
        std::sort(b_links.begin(), b_links.end(), by_order);
        if (common) {
          // Align the far ends through the common lanes: on them, b's arc length = a's + offset.
          double offset = 0.0;
          double last_common_a = -1.0;
          for (const size_t i : members) {
            const Tuple& t = tuples[i];
            if (t.common && t.interval.a_from > last_common_a) {
              last_common_a = t.interval.a_from;
              offset = t.interval.b_from - t.interval.a_from;
            }
          }
          const double a_length = a.road.centreline.length();
          const double b_length = b.road.centreline.length();
          const double end = std::min(
              {std::max(conflict.a_to_m, conflict.b_to_m - offset), a_length, b_length - offset});
          conflict.a_to_m = end;
          conflict.b_to_m = end + offset;
        }
        if (start) {
          conflict.kind = ConflictKind::kShare;
          conflict.priority = Priority::kNone;
        } else {
          conflict.kind = common ? ConflictKind::kMerge : ConflictKind::kCross;
          conflict.priority = priority_at(net, a_links, b_links);
        }
        conflicts.push_back(conflict);
      }
    }
  }
  std::sort(conflicts.begin(), conflicts.end(), [](const Conflict& x, const Conflict& y) {
    return std::tie(x.a, x.b, x.a_from_m) < std::tie(y.a, y.b, y.a_from_m);
  });
  return conflicts;
}

}  // namespace crossplan::road::detail
