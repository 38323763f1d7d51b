#include "path_set_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "checks.hpp"

namespace crossplan::road::testing {

// SUMO's lane length attribute is its shape's length in netconvert-made nets.
void expect_lengths_are_shape_lengths(const Net& net) {
  for (const Lane& lane : net.lanes) {
    double length = 0.0;
    for (size_t i = 1; i < lane.shape.size(); ++i) {
      length += (lane.shape[i] - lane.shape[i - 1]).norm();
    }
    EXPECT_NEAR(lane.length_m, length, 0.011) << lane.id;
  }
}

// Checks every path against the net: connected lanes, lengths, bookkeeping.
void expect_well_formed(const Net& net, const PathSet& set, const BuildOptions& options,
                        double length_tolerance) {
  ASSERT_EQ(set.overlap_coefficient.size(), set.paths.size());
  std::set<std::string> ids;
  for (const RoadPath& path : set.paths) {
    EXPECT_TRUE(ids.insert(path.id).second) << "duplicate id " << path.id;
    EXPECT_EQ(connection_gap(net, path), "");
    // The smooth curve through SUMO's polygonal turns is a little longer than the polygon (a chord
    // turning by θ is (θ/2)/sin(θ/2) shorter than its arc): 0.1-0.2% on paths with tight turns.
    EXPECT_LT(relative_length_error(net, path, options.run_in_m, options.run_out_m),
              length_tolerance)
        << path.id;
    ASSERT_EQ(path.lane_start_m.size(), path.lanes.size());
    EXPECT_EQ(path.lane_start_m.front(), 0.0);
    EXPECT_TRUE(std::is_sorted(path.lane_start_m.begin(), path.lane_start_m.end())) << path.id;
    EXPECT_DOUBLE_EQ(path.area_entry_m, path.lane_start_m[1]);
    // A path ending inside the area (RoadPath::leaves_area) has all of its last lane.
    EXPECT_DOUBLE_EQ(path.area_exit_m,
                     path.leaves_area ? path.lane_start_m.back() : path.centreline.length());
    const Lane& entry = net.lane(path.lanes.front());
    const Lane& exit = net.lane(path.lanes.back());
    EXPECT_EQ(path.from_edge, entry.edge);
    EXPECT_EQ(path.to_edge, exit.edge);
    EXPECT_NEAR(path.area_entry_m, std::min(entry.length_m, options.run_in_m),
                2e-3 * path.centreline.length());
    // The centreline ends on the lanes: the entry lane's end and the exit lane's start.
    EXPECT_LT((path.centreline.position(path.area_entry_m) - entry.shape.back()).norm(), 0.05);
    EXPECT_LT((path.centreline.position(path.area_exit_m) -
               (path.leaves_area ? exit.shape.front() : exit.shape.back()))
                  .norm(),
              0.05);
    double slowest = 1e300;
    const size_t inside = path.leaves_area ? path.lanes.size() - 1 : path.lanes.size();
    for (size_t k = 1; k < inside; ++k) {
      slowest = std::min(slowest, net.lane(path.lanes[k]).speed_mps);
    }
    EXPECT_DOUBLE_EQ(path.speed_limit_mps, slowest) << path.id;
  }
  for (const Conflict& c : set.conflicts) {
    // Share and merge zones end at the same place on both paths: on their common lanes,
    // p_b - p_a = b_to_m - a_to_m.
    if (c.kind != ConflictKind::kCross) {
      const RoadPath& a = set.paths[static_cast<size_t>(c.a)];
      const RoadPath& b = set.paths[static_cast<size_t>(c.b)];
      int common = 0;
      for (size_t i = 0; i < a.lanes.size(); ++i) {
        for (size_t j = 0; j < b.lanes.size(); ++j) {
          // A common lane of this zone starts in it on both paths (two paths can merge twice,
          // e.g. on the inner lane of a ring, with zones that touch).
          if (a.lanes[i] == b.lanes[j] && a.lane_start_m[i] >= c.a_from_m &&
              a.lane_start_m[i] < c.a_to_m && b.lane_start_m[j] >= c.b_from_m &&
              b.lane_start_m[j] < c.b_to_m) {
            // (Centimetres apart: the two splines differ slightly where their neighbours do.)
            EXPECT_NEAR(b.lane_start_m[j] - a.lane_start_m[i], c.b_to_m - c.a_to_m, 0.1)
                << a.id << " x " << b.id << " on " << a.lanes[i];
            ++common;
          }
        }
      }
      EXPECT_GT(common, 0) << a.id << " x " << b.id;
    }
    EXPECT_LT(c.a, c.b);
    EXPECT_LE(c.a_from_m, c.a_to_m);
    EXPECT_LE(c.b_from_m, c.b_to_m);
    EXPECT_GE(c.a_from_m, 0.0);
    EXPECT_LE(c.a_to_m, set.paths[static_cast<size_t>(c.a)].centreline.length() + 1e-9);
    EXPECT_LE(c.b_to_m, set.paths[static_cast<size_t>(c.b)].centreline.length() + 1e-9);
  }
}

// In a roundabout every merge is an entry joining the ring, and the ring has priority.
void expect_entries_yield_to_ring(const PathSet& set) {
  int merges = 0;
  for (const Conflict& c : set.conflicts) {
    if (c.kind != ConflictKind::kMerge) {
      continue;
    }
    ++merges;
    const RoadPath& a = set.paths[static_cast<size_t>(c.a)];
    const RoadPath& b = set.paths[static_cast<size_t>(c.b)];
    // The entering path's zone starts on its entry connection (before its first ring lane).
    const bool a_enters = c.a_from_m < a.lane_start_m[2];
    const bool b_enters = c.b_from_m < b.lane_start_m[2];
    ASSERT_NE(a_enters, b_enters) << a.id << " x " << b.id;
    EXPECT_EQ(c.priority, a_enters ? Priority::kB : Priority::kA) << a.id << " x " << b.id;
  }
  EXPECT_GT(merges, 0);
}

}  // namespace crossplan::road::testing
