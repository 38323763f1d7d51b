#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/overlap.hpp"
#include "support/checks.hpp"
#include "support/nets.hpp"
#include "support/path_set_checks.hpp"

namespace crossplan::road {
namespace {

using testing::expect_entries_yield_to_ring;
using testing::expect_lengths_are_shape_lengths;
using testing::expect_well_formed;

using testing::conflicts_between;
using testing::find_path;
using testing::source_dir;

const Net& threeway() {
  static const Net net = read_net(source_dir() / "sumo_scenarios/threeway/threeway.net.xml");
  return net;
}

const Net& roundabout() {
  static const Net net = read_net(source_dir() / "sumo_scenarios/roundabout/roundabout.net.xml");
  return net;
}

std::string build_error(const Net& net, const std::vector<std::string>& junctions) {
  try {
    build_path_set(net, junctions);
  } catch (const core::Error& error) {
    return error.what();
  }
  return "";
}

TEST(PathSet, ThreewayHasSixPaths) {
  const PathSet set = build_path_set(threeway(), {"C"});
  expect_well_formed(threeway(), set);
  expect_lengths_are_shape_lengths(threeway());
  ASSERT_EQ(set.paths.size(), 6u);
  // Straight through: within 0.1 % of SUMO's lengths.
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"W_in", "E_out"}, {"E_in", "W_out"}}) {
    const RoadPath& path = set.paths[static_cast<size_t>(find_path(set, from, to))];
    EXPECT_LT(testing::relative_length_error(threeway(), path, 50.0, 30.0), 1e-3);
  }
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{"W_in", "E_out"},
                                                        {"W_in", "S_out"},
                                                        {"E_in", "W_out"},
                                                        {"E_in", "S_out"},
                                                        {"S_in", "E_out"},
                                                        {"S_in", "W_out"}}) {
    EXPECT_GE(find_path(set, from, to), 0) << from << " -> " << to;
  }
  EXPECT_EQ(set.paths[static_cast<size_t>(find_path(set, "S_in", "E_out"))].id, "S_in_0>E_out_0");
  for (const double q : set.overlap_coefficient) {
    EXPECT_DOUBLE_EQ(q, 0.5);  // two paths per entry lane
  }
}

TEST(PathSet, ThreewayConflictsAndPriorities) {
  const PathSet set = build_path_set(threeway(), {"C"});
  const int major_straight = find_path(set, "W_in", "E_out");
  const int major_left = find_path(set, "E_in", "S_out");
  const int major_right = find_path(set, "W_in", "S_out");
  const int opposite_straight = find_path(set, "E_in", "W_out");
  const int minor_left = find_path(set, "S_in", "W_out");
  const int minor_right = find_path(set, "S_in", "E_out");

  auto only = [&](int i, int j) {
    const auto found = conflicts_between(set, i, j);
    EXPECT_EQ(found.size(), 1u) << set.paths[static_cast<size_t>(i)].id << " x "
                                << set.paths[static_cast<size_t>(j)].id;
    return found.empty() ? Conflict{} : found.front();
  };
  // The minor road yields to the major road everywhere; a left turn yields to oncoming traffic.
  const Conflict cross = only(minor_left, major_straight);
  EXPECT_EQ(cross.kind, ConflictKind::kCross);
  EXPECT_EQ(cross.priority, Priority::kB);
  const Conflict merge_left = only(minor_left, opposite_straight);
  EXPECT_EQ(merge_left.kind, ConflictKind::kMerge);
  EXPECT_EQ(merge_left.priority, Priority::kB);
  const Conflict merge_right = only(minor_right, major_straight);
  EXPECT_EQ(merge_right.kind, ConflictKind::kMerge);
  EXPECT_EQ(merge_right.priority, Priority::kB);
  const Conflict oncoming = only(major_left, major_straight);
  EXPECT_EQ(oncoming.kind, ConflictKind::kCross);
  EXPECT_EQ(oncoming.priority, Priority::kB);
  const Conflict left_vs_minor = only(major_left, minor_left);
  EXPECT_EQ(left_vs_minor.kind, ConflictKind::kCross);
  EXPECT_EQ(left_vs_minor.priority, Priority::kA);
  const Conflict into_minor = only(major_left, major_right);
  EXPECT_EQ(into_minor.kind, ConflictKind::kMerge);
  EXPECT_EQ(into_minor.priority, Priority::kB);
  const Conflict share = only(major_straight, major_right);
  EXPECT_EQ(share.kind, ConflictKind::kShare);
  EXPECT_EQ(share.priority, Priority::kNone);
  EXPECT_DOUBLE_EQ(share.a_from_m, 0.0);
  EXPECT_DOUBLE_EQ(share.b_from_m, 0.0);
  const RoadPath& straight = set.paths[static_cast<size_t>(major_straight)];
  EXPECT_GE(share.a_to_m, straight.area_entry_m);  // the common lane, then the split
  EXPECT_LT(share.a_to_m, straight.area_exit_m);
  // Paths that never meet: no conflict.
  EXPECT_TRUE(conflicts_between(set, major_right, opposite_straight).empty());
  // A merge zone runs from the junction to the end of the common exit lane.
  EXPECT_NEAR(merge_right.a_to_m, set.paths[static_cast<size_t>(minor_right)].centreline.length(),
              0.01);
  EXPECT_LT(merge_right.a_from_m, set.paths[static_cast<size_t>(minor_right)].area_exit_m);

  // Crossing zones contain the centrelines' crossing point and are a few metres long.
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{
           {minor_left, major_straight}, {major_left, major_straight}, {major_left, minor_left}}) {
    const Conflict c = only(i, j);
    const RoadPath& a = set.paths[static_cast<size_t>(i)];
    const RoadPath& b = set.paths[static_cast<size_t>(j)];
    const auto crossing = testing::closest_approach(a, a.area_entry_m, a.area_exit_m, b,
                                                    b.area_entry_m, b.area_exit_m);
    EXPECT_LT(crossing.distance_m, 0.05);
    EXPECT_GT(crossing.a_m, c.a_from_m + 1.0);
    EXPECT_LT(crossing.a_m, c.a_to_m - 1.0);
    EXPECT_GT(crossing.b_m, c.b_from_m + 1.0);
    EXPECT_LT(crossing.b_m, c.b_to_m - 1.0);
    EXPECT_LT(c.a_to_m - c.a_from_m, 12.0);
    EXPECT_LT(c.b_to_m - c.b_from_m, 12.0);
  }
}

TEST(PathSet, RoundaboutEntriesYieldToTheRing) {
  const PathSet set = build_path_set(roundabout(), {"rE", "rN", "rW", "rS"});
  expect_well_formed(roundabout(), set);
  expect_lengths_are_shape_lengths(roundabout());
  ASSERT_EQ(set.paths.size(), 16u);  // 4 entries x 4 exits (the ring allows turning back)
  for (const char* from : {"E_in", "N_in", "W_in", "S_in"}) {
    for (const char* to : {"E_out", "N_out", "W_out", "S_out"}) {
      EXPECT_GE(find_path(set, from, to), 0) << from << " -> " << to;
    }
  }
  for (const double q : set.overlap_coefficient) {
    EXPECT_DOUBLE_EQ(q, 0.25);
  }
  expect_entries_yield_to_ring(set);
  // The ego of the bundled scenario: S_in -> N_out via ring_SE, ring_EN.
  const RoadPath& ego = set.paths[static_cast<size_t>(find_path(set, "S_in", "N_out"))];
  EXPECT_EQ(ego.lanes, (std::vector<std::string>{"S_in_0", ":rS_0_0", "ring_SE_0", ":rE_2_0",
                                                 "ring_EN_0", ":rN_1_0", "N_out_0"}));
  // On the ring the centreline follows the ring lane (radius 21.6 m): curvature ~ 1/21.6.
  const double mid_ring = 0.5 * (ego.lane_start_m[2] + ego.lane_start_m[3]);
  EXPECT_NEAR(ego.centreline.curvature(mid_ring), 1.0 / 21.6, 0.2 / 21.6);
}

TEST(PathSet, LaneSpeedsAreTheNetsLaneSpeeds) {
  const PathSet set = build_path_set(roundabout(), {"rE", "rN", "rW", "rS"});
  for (const RoadPath& path : set.paths) {
    ASSERT_EQ(path.lane_speed_mps.size(), path.lanes.size()) << path.id;
    double lowest_inside = 1e300;
    for (std::size_t k = 0; k < path.lanes.size(); ++k) {
      const Lane& lane =
          roundabout().lanes[static_cast<size_t>(roundabout().lane_index.at(path.lanes[k]))];
      EXPECT_DOUBLE_EQ(path.lane_speed_mps[k], lane.speed_mps) << path.lanes[k];
      if (k > 0 && k + 1 < path.lanes.size()) {
        lowest_inside = std::min(lowest_inside, lane.speed_mps);
      }
    }
    EXPECT_DOUBLE_EQ(path.speed_limit_mps, lowest_inside) << path.id;
    // Approaches are faster than netconvert's turn speeds on the junctions.
    EXPECT_GT(path.lane_speed_mps.front(), path.speed_limit_mps) << path.id;
  }
}

TEST(PathSet, BolognaRoundabout) {
  const auto file = testing::shared_dir() / "real_scenarios/bologna_acosta/acosta_buslanes.net.xml";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "shared Bologna scenario not found at " << file << " (needs ../shared)";
  }
  const Net net = read_net(file);
  const std::vector<std::string> area{"20a", "20b", "20c", "39", "39a", "40", "41", "42"};
  const PathSet set = build_path_set(net, area);
  expect_well_formed(net, set);
  const std::set<std::string> nodes(area.begin(), area.end());
  std::set<std::string> inner_entries;
  for (const RoadPath& path : set.paths) {
    EXPECT_FALSE(nodes.contains(net.edge(path.from_edge).from)) << path.id;
    EXPECT_TRUE(nodes.contains(net.edge(path.from_edge).to)) << path.id;
    EXPECT_TRUE(nodes.contains(net.edge(path.to_edge).from)) << path.id;
    EXPECT_EQ(nodes.contains(net.edge(path.to_edge).to), !path.leaves_area) << path.id;
    if (!path.leaves_area) {
      inner_entries.insert(path.lanes.front());
    }
  }
  expect_entries_yield_to_ring(set);
  // The ring has two lanes and every exit leaves from the outer one (_0): the entries onto the
  // inner lane still have their paths, once round the inner lane (a SUMO driver there changes
  // lanes to leave), and the one from 59_1 crosses the outer ring lane at 39a, yielding to it
  // (before, such cars were put on the 59_0 paths, 3.2 m to the right, merging instead).
  EXPECT_EQ(inner_entries, (std::set<std::string>{"127_1", "56b_1", "59_1"}));
  const int inner = set.index_of("59_1>77cd_1");
  const int ring = set.index_of("56b_0>79_0");
  ASSERT_GE(inner, 0);
  ASSERT_GE(ring, 0);
  const RoadPath& inner_path = set.paths[static_cast<size_t>(inner)];
  EXPECT_EQ(std::count_if(inner_path.lanes.begin(), inner_path.lanes.end(),
                          [](const std::string& lane) { return lane.ends_with("_1"); }),
            static_cast<long>(inner_path.lanes.size()));
  bool crosses_at_39a = false;
  for (const Conflict& c : set.conflicts) {
    if (std::set<int>{c.a, c.b} == std::set<int>{inner, ring} && c.kind == ConflictKind::kCross) {
      crosses_at_39a = true;
      EXPECT_EQ(c.priority, c.a == ring ? Priority::kA : Priority::kB);
      EXPECT_LT(c.a == ring ? c.a_from_m : c.b_from_m, 40.0);  // the ego's merge from 59_0: 34.9
    }
  }
  EXPECT_TRUE(crosses_at_39a);
  EXPECT_EQ(default_area(net, {"127", "77[1][0]", "77ab", "77bc", "21a"}).size(), 8u);
}

TEST(PathSet, RunInAndRunOutAreConfigurable) {
  BuildOptions options;
  options.run_in_m = 20.0;
  options.run_out_m = 10.0;
  const PathSet set = build_path_set(threeway(), {"C"}, options);
  // With 30 m of straight lanes the turns weigh more in the relative length error.
  expect_well_formed(threeway(), set, options, 5e-3);
  for (const RoadPath& path : set.paths) {
    EXPECT_NEAR(path.area_entry_m, 20.0, 0.05);
    EXPECT_NEAR(path.centreline.length() - path.area_exit_m, 10.0, 0.05);
  }
}

TEST(PathSet, Errors) {
  EXPECT_NE(build_error(threeway(), {"C", "Nope"}).find("'Nope'"), std::string::npos);
  EXPECT_NE(build_error(threeway(), {}).find("no junctions"), std::string::npos);
  // The whole net as the area: nothing enters it.
  const std::string closed = build_error(threeway(), {"C", "aW", "aE", "aS"});
  EXPECT_NE(closed.find("no lane for cars enters the area C,aW,aE,aS"), std::string::npos)
      << closed;
  // A dead end: lanes enter but nothing leaves.
  EXPECT_NE(build_error(threeway(), {"aS"}).find("no path"), std::string::npos);
}

TEST(DefaultArea, FirstJunctionWhereTheRouteYields) {
  EXPECT_EQ(default_area(threeway(), {"S_in", "E_out"}), (std::vector<std::string>{"C"}));
  EXPECT_EQ(default_area(roundabout(), {"S_in", "ring_SE", "ring_EN", "N_out"}).size(), 4u);
  const auto ring = default_area(roundabout(), {"S_in", "ring_SE", "ring_EN", "N_out"});
  EXPECT_EQ(std::set<std::string>(ring.begin(), ring.end()),
            (std::set<std::string>{"rE", "rN", "rW", "rS"}));
  auto error_of = [](const Net& net, const std::vector<std::string>& route) -> std::string {
    try {
      default_area(net, route);
    } catch (const core::Error& error) {
      return error.what();
    }
    return "";
  };
  // The major road never yields.
  EXPECT_NE(error_of(threeway(), {"W_in", "E_out"}).find("no unsignalized junction"),
            std::string::npos);
  EXPECT_NE(error_of(threeway(), {"S_in", "Bogus"}).find("'Bogus'"), std::string::npos);
  EXPECT_NE(error_of(threeway(), {"S_in", "W_in"}).find("no connection"), std::string::npos);
}

TEST(OverlapCoefficient, EqualSplitPerEntryLane) {
  auto path = [](std::vector<std::string> lanes) {
    return RoadPath{.id = lanes.front() + ">" + lanes.back(),
                    .from_edge = "",
                    .to_edge = "",
                    .lanes = lanes,
                    .centreline = geometry::Path({{0.0, 0.0}, {1.0, 0.0}}),
                    .speed_limit_mps = 10.0,
                    .area_entry_m = 0.0,
                    .area_exit_m = 1.0,
                    .lane_start_m = {},
                    .lane_speed_mps = {},
                    .leaves_area = true};
  };
  const std::vector<RoadPath> paths{path({"a_0", ":j_0_0", "x_0"}), path({"a_0", ":j_1_0", "y_0"}),
                                    path({"b_0", ":j_2_0", "x_0"}), path({"a_0", ":j_3_0", "z_0"})};
  const auto q = overlap_coefficients(paths);
  ASSERT_EQ(q.size(), 4u);
  EXPECT_DOUBLE_EQ(q[0], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(q[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(q[2], 1.0);
  EXPECT_DOUBLE_EQ(q[3], 1.0 / 3.0);
}

// The links that must yield (state m: the minor road's turns and the major road's left turn)
// are each path's minor links, at the start of the link's internal lane, with SUMO's default
// visibility of 4.5 m (the net sets none); the major road's straight and right turn have none.
TEST(PathSet, MinorLinksAreTheLinksThatMustYield) {
  const PathSet set = build_path_set(threeway(), {"C"});
  for (const auto& [from, to, minor] :
       std::vector<std::tuple<std::string, std::string, bool>>{{"E_in", "W_out", false},
                                                               {"E_in", "S_out", true},
                                                               {"S_in", "E_out", true},
                                                               {"S_in", "W_out", true},
                                                               {"W_in", "S_out", false},
                                                               {"W_in", "E_out", false}}) {
    const RoadPath& path = set.paths[static_cast<size_t>(find_path(set, from, to))];
    if (!minor) {
      EXPECT_TRUE(path.minor_links.empty()) << path.id;
      continue;
    }
    ASSERT_EQ(path.minor_links.size(), 1u) << path.id;
    EXPECT_DOUBLE_EQ(path.minor_links[0].at_m, path.area_entry_m) << path.id;
    EXPECT_DOUBLE_EQ(path.minor_links[0].visibility_m, 4.5) << path.id;
  }
}

}  // namespace
}  // namespace crossplan::road
