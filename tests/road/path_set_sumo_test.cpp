// Path sets of nets that netconvert builds in the test, and SUMO's sumolib as an oracle for the
// Bologna roundabout.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"
#include "support/nets.hpp"
#include "support/path_set_checks.hpp"

namespace crossplan::road {
namespace {

using testing::conflicts_between;
using testing::find_path;
using testing::netconvert;
using testing::TempDir;

using Pairs = std::multiset<std::pair<std::string, std::string>>;

Pairs edge_pairs(const PathSet& set) {
  Pairs pairs;
  for (const RoadPath& path : set.paths) {
    pairs.insert({path.from_edge, path.to_edge});
  }
  return pairs;
}

// The single conflict between two paths (a = the first), or a failure.
Conflict only(const PathSet& set, int i, int j) {
  const auto found = conflicts_between(set, i, j);
  EXPECT_EQ(found.size(), 1u) << set.paths[static_cast<size_t>(i)].id << " x "
                              << set.paths[static_cast<size_t>(j)].id;
  return found.empty() ? Conflict{} : found.front();
}

const char* kTeeNodes = R"(<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="W" x="-80" y="0" type="dead_end"/>
  <node id="E" x="80" y="0" type="dead_end"/>
  <node id="S" x="0" y="-80" type="dead_end"/>
</nodes>)";
const char* kTeeEdges = R"(<edges>
  <edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="CW" from="C" to="W" priority="2" numLanes="1" speed="13.89"/>
  <edge id="EC" from="E" to="C" priority="2" numLanes="1" speed="13.89"/>
  <edge id="CE" from="C" to="E" priority="2" numLanes="1" speed="13.89"/>
  <edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="13.89"/>
  <edge id="CS" from="C" to="S" priority="1" numLanes="1" speed="13.89"/>
</edges>)";

TEST(PathSetSumo, TeeJunctionWithoutTurnaroundsHasSixPaths) {
  TempDir dir("tee");
  const Net net = read_net(netconvert(dir, kTeeNodes, kTeeEdges, "--no-turnarounds true"));
  testing::expect_lengths_are_shape_lengths(net);
  const PathSet set = build_path_set(net, {"C"});
  testing::expect_well_formed(net, set);
  EXPECT_EQ(
      edge_pairs(set),
      (Pairs{{"WC", "CE"}, {"WC", "CS"}, {"EC", "CW"}, {"EC", "CS"}, {"SC", "CE"}, {"SC", "CW"}}));
  // The minor road yields to both major directions.
  EXPECT_EQ(only(set, find_path(set, "SC", "CW"), find_path(set, "WC", "CE")).priority,
            Priority::kB);
  EXPECT_EQ(only(set, find_path(set, "SC", "CE"), find_path(set, "WC", "CE")).kind,
            ConflictKind::kMerge);
}

TEST(PathSetSumo, TeeJunctionWithTurnarounds) {
  TempDir dir("tee_u");
  const Net net = read_net(netconvert(dir, kTeeNodes, kTeeEdges, ""));
  const PathSet set = build_path_set(net, {"C"});
  testing::expect_well_formed(net, set);
  EXPECT_EQ(edge_pairs(set), (Pairs{{"WC", "CE"},
                                    {"WC", "CS"},
                                    {"WC", "CW"},
                                    {"EC", "CW"},
                                    {"EC", "CS"},
                                    {"EC", "CE"},
                                    {"SC", "CE"},
                                    {"SC", "CW"},
                                    {"SC", "CS"}}));
}

TEST(PathSetSumo, PriorityCross) {
  TempDir dir("cross_priority");
  const Net net = read_net(netconvert(dir, testing::cross_nodes("priority"), testing::cross_edges(),
                                      "--no-turnarounds true"));
  const PathSet set = build_path_set(net, {"C"});
  testing::expect_well_formed(net, set);
  ASSERT_EQ(set.paths.size(), 12u);
  const int sn = find_path(set, "SC", "CN");
  const int ns = find_path(set, "NC", "CS");
  const int we = find_path(set, "WC", "CE");
  const int ew = find_path(set, "EC", "CW");
  const int es = find_path(set, "EC", "CS");  // major left
  const int sw = find_path(set, "SC", "CW");  // minor left
  // Minor straight crosses both major directions and yields.
  for (const int major : {we, ew}) {
    const Conflict c = only(set, sn, major);
    EXPECT_EQ(c.kind, ConflictKind::kCross);
    EXPECT_EQ(c.priority, Priority::kB);
  }
  EXPECT_TRUE(conflicts_between(set, sn, ns).empty());
  // The major left turn yields to the oncoming straight, has priority over the minor road.
  EXPECT_EQ(only(set, es, we).priority, Priority::kB);
  EXPECT_EQ(only(set, es, sn).priority, Priority::kA);
  // Turning onto the major road: merge, the major straight has priority.
  const Conflict merge = only(set, sw, ew);
  EXPECT_EQ(merge.kind, ConflictKind::kMerge);
  EXPECT_EQ(merge.priority, Priority::kB);
}

TEST(PathSetSumo, RightBeforeLeftCross) {
  TempDir dir("cross_rbl");
  const Net net = read_net(netconvert(dir, testing::cross_nodes("right_before_left"),
                                      testing::cross_edges(), "--no-turnarounds true"));
  const PathSet set = build_path_set(net, {"C"});
  testing::expect_well_formed(net, set);
  const int sn = find_path(set, "SC", "CN");
  const int we = find_path(set, "WC", "CE");
  const int ew = find_path(set, "EC", "CW");
  const int ns = find_path(set, "NC", "CS");
  // Whoever comes from the right goes first: for a vehicle from the south the east is on its
  // right, for one from the west the south.
  EXPECT_EQ(only(set, sn, we).priority, Priority::kA);
  EXPECT_EQ(only(set, sn, ew).priority, Priority::kB);
  EXPECT_EQ(only(set, ns, we).priority, Priority::kB);
  EXPECT_EQ(only(set, ns, ew).priority, Priority::kA);
}

TEST(PathSetSumo, AllwayStopHasNoPriority) {
  TempDir dir("cross_allway");
  const Net net = read_net(netconvert(dir, testing::cross_nodes("allway_stop"),
                                      testing::cross_edges(), "--no-turnarounds true"));
  const PathSet set = build_path_set(net, {"C"});
  // Everyone stops; straight crossings are first come, first served. (SUMO still orders the two
  // opposite left turns inside the junction, so not every pair has kNone.)
  const int sn = find_path(set, "SC", "CN");
  const int ns = find_path(set, "NC", "CS");
  for (const int straight : {sn, ns}) {
    for (const int other : {find_path(set, "WC", "CE"), find_path(set, "EC", "CW")}) {
      const Conflict c = only(set, straight, other);
      EXPECT_EQ(c.kind, ConflictKind::kCross);
      EXPECT_EQ(c.priority, Priority::kNone);
    }
  }
  EXPECT_EQ(default_area(net, {"SC", "CN"}), (std::vector<std::string>{"C"}));
}

TEST(PathSetSumo, RoundaboutEntriesYield) {
  TempDir dir("roundabout");
  // A square 4-node ring, declared as a roundabout (netconvert would not guess it).
  const std::string nodes = R"(<nodes>
  <node id="r0" x="25" y="0" type="priority"/><node id="r1" x="0" y="25" type="priority"/>
  <node id="r2" x="-25" y="0" type="priority"/><node id="r3" x="0" y="-25" type="priority"/>
  <node id="a0" x="125" y="0" type="dead_end"/><node id="a1" x="0" y="125" type="dead_end"/>
  <node id="a2" x="-125" y="0" type="dead_end"/><node id="a3" x="0" y="-125" type="dead_end"/>
</nodes>)";
  std::string edges = "<edges>\n";
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i);
    const std::string r = std::string("r").append(n);
    const std::string next = std::string("r").append(std::to_string((i + 1) % 4));
    const std::string a = std::string("a").append(n);
    edges.append("<edge id=\"").append(r).append(next).append("\" from=\"").append(r);
    edges.append("\" to=\"")
        .append(next)
        .append("\" priority=\"3\" numLanes=\"1\" speed=\"8\"/>\n");
    edges.append("<edge id=\"in").append(n).append("\" from=\"").append(a).append("\" to=\"");
    edges.append(r).append("\" priority=\"2\" numLanes=\"1\" speed=\"13.89\"/>\n");
    edges.append("<edge id=\"out").append(n).append("\" from=\"").append(r).append("\" to=\"");
    edges.append(a).append("\" priority=\"2\" numLanes=\"1\" speed=\"13.89\"/>\n");
  }
  edges += "<roundabout nodes=\"r0 r1 r2 r3\" edges=\"r0r1 r1r2 r2r3 r3r0\"/>\n</edges>\n";
  const Net net = read_net(netconvert(dir, nodes, edges, "--no-turnarounds true"));
  const PathSet set = build_path_set(net, {"r0", "r1", "r2", "r3"});
  testing::expect_well_formed(net, set);
  EXPECT_EQ(set.paths.size(), 16u);
  testing::expect_entries_yield_to_ring(set);
  EXPECT_EQ(default_area(net, {"in3", "r3r0", "out0"}).size(), 4u);
}

// The (entry lane, exit lane) pairs sumolib finds through the area (support/sumolib_paths.py).
Pairs sumolib_pairs(const std::filesystem::path& net, const std::string& area) {
  const std::string command =
      "SUMO_HOME=/usr/share/sumo /usr/bin/python3 '" +
      (testing::source_dir() / "tests/road/support/sumolib_paths.py").string() + "' '" +
      net.string() + "' " + area;
  Pairs pairs;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return pairs;
  }
  std::array<char, 256> line{};
  while (fgets(line.data(), line.size(), pipe) != nullptr) {
    const std::string text(line.data());
    const auto space = text.find(' ');
    EXPECT_NE(space, std::string::npos) << text;
    if (space != std::string::npos) {
      pairs.insert({text.substr(0, space), text.substr(space + 1, text.find('\n') - space - 1)});
    }
  }
  EXPECT_EQ(pclose(pipe), 0) << command;
  return pairs;
}

Pairs lane_pairs(const PathSet& set) {
  Pairs pairs;
  for (const RoadPath& path : set.paths) {
    if (path.leaves_area) {  // sumolib's paths are the ones from an entry to an exit
      pairs.insert({path.lanes.front(), path.lanes.back()});
    }
  }
  return pairs;
}

TEST(PathSetSumo, TwoLaneGridMatchesSumolib) {
  TempDir dir("grid");
  const auto net_file = dir.path() / "grid.net.xml";
  const std::string command =
      "SUMO_HOME=/usr/share/sumo netgenerate --no-warnings true --grid --grid.number=3 "
      "--grid.length=100 --grid.attach-length=60 --default.lanenumber=2 "
      "--default-junction-type=priority -o '" +
      net_file.string() + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Net net = read_net(net_file);
  testing::expect_lengths_are_shape_lengths(net);
  for (const std::vector<std::string>& area :
       std::vector<std::vector<std::string>>{{"B1"}, {"B1", "C1"}}) {
    std::string ids;
    for (const std::string& id : area) {
      ids += (ids.empty() ? "" : ",") + id;
    }
    const PathSet set = build_path_set(net, area);
    testing::expect_well_formed(net, set);
    const Pairs expected = sumolib_pairs(net_file, ids);
    EXPECT_FALSE(expected.empty()) << ids;
    EXPECT_EQ(lane_pairs(set), expected) << ids;
    int crossings = 0;
    for (const Conflict& c : set.conflicts) {
      if (c.kind == ConflictKind::kCross) {
        ++crossings;
        if (area.size() > 1) {
          continue;  // in a multi-node area a path may loop back and cross its parallel twin
        }
        // At one junction, the paths between the same two edges on parallel lanes never cross.
        EXPECT_NE(net.lane(set.paths[static_cast<size_t>(c.a)].lanes.front()).edge +
                      net.lane(set.paths[static_cast<size_t>(c.a)].lanes.back()).edge,
                  net.lane(set.paths[static_cast<size_t>(c.b)].lanes.front()).edge +
                      net.lane(set.paths[static_cast<size_t>(c.b)].lanes.back()).edge)
            << ids;
      }
    }
    EXPECT_GT(crossings, 0) << ids;
  }
}

// A bus-only lane (Bologna's 77[0]_0, allow="bus") has paths of its own, for buses: without them
// its buses were put on the car paths of the lane beside it. Lanes of no road vehicle class (a
// sidewalk) still have none.
TEST(PathSetSumo, BusLaneHasPathsForBuses) {
  TempDir dir("buslane");
  std::string edges = testing::cross_edges();
  for (const auto& [plain, changed] : std::vector<std::pair<std::string, std::string>>{
           {R"(<edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="13.89"/>)",
            R"(<edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="13.89" )"
            R"(allow="bus"/>)"},
           {R"(<edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="13.89"/>)",
            R"(<edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="13.89" )"
            R"(sidewalkWidth="2"/>)"}}) {
    const auto at = edges.find(plain);
    ASSERT_NE(at, std::string::npos) << plain;
    edges.replace(at, plain.size(), changed);
  }
  const auto net_file =
      netconvert(dir, testing::cross_nodes("priority"), edges, "--no-turnarounds true");
  const Net net = read_net(net_file);
  ASSERT_EQ(net.lane("SC_0").allowed, vclass_bit("bus"));
  ASSERT_EQ(net.lane("WC_0").allowed, vclass_bit("pedestrian"));
  const PathSet set = build_path_set(net, {"C"});
  testing::expect_well_formed(net, set);
  EXPECT_EQ(lane_pairs(set), sumolib_pairs(net_file, "C"));
  int bus_paths = 0;
  for (const RoadPath& path : set.paths) {
    EXPECT_NE(path.lanes.front(), "WC_0");  // the sidewalk
    if (path.from_edge == "SC") {
      ++bus_paths;
      EXPECT_EQ(path.vclasses, vclass_bit("bus")) << path.id;
      EXPECT_EQ(vclass_names(path.vclasses), "bus");
    } else {
      EXPECT_EQ(vclass_names(path.vclasses), "all") << path.id;
    }
  }
  EXPECT_EQ(bus_paths, 3);  // right, straight, left
  EXPECT_GE(find_path(set, "WC", "CE"), 0);
}

TEST(PathSetSumo, BolognaMatchesSumolib) {
  const auto file = testing::shared_dir() / "real_scenarios/bologna_acosta/acosta_buslanes.net.xml";
  if (!std::filesystem::exists(file)) {
    GTEST_SKIP() << "shared Bologna scenario not found at " << file << " (needs ../shared)";
  }
  const Pairs expected = sumolib_pairs(file, "20a,20b,20c,39,39a,40,41,42");
  ASSERT_FALSE(expected.empty());
  const Net net = read_net(file);
  const PathSet set = build_path_set(net, {"20a", "20b", "20c", "39", "39a", "40", "41", "42"});
  testing::expect_well_formed(net, set);
  const Pairs actual = lane_pairs(set);
  EXPECT_EQ(actual, expected);
}

// A T junction whose major road (W-E) has a prioritized pedestrian crossing over its west arm:
// a car going straight east -> west yields to pedestrians only, which makes no planning area.
TEST(DefaultAreaSumo, PedestrianCrossingIsNoArea) {
  TempDir dir("crossing");
  const std::string nodes = R"(<nodes>
  <node id="C" x="0" y="0" type="priority"/><node id="W" x="-100" y="0" type="dead_end"/>
  <node id="E" x="100" y="0" type="dead_end"/><node id="S" x="0" y="-100" type="dead_end"/>
</nodes>)";
  std::string edges = "<edges>\n";
  for (const char* arm : {"W", "E", "S"}) {
    const std::string a = arm;
    const std::string priority = a == "S" ? "1" : "2";
    edges += "<edge id=\"" + a + "C\" from=\"" + a + "\" to=\"C\" priority=\"" + priority +
             "\" numLanes=\"1\" speed=\"13.89\" sidewalkWidth=\"2\"/>\n";
    edges += "<edge id=\"C" + a + "\" from=\"C\" to=\"" + a + "\" priority=\"" + priority +
             "\" numLanes=\"1\" speed=\"13.89\" sidewalkWidth=\"2\"/>\n";
  }
  edges += "</edges>\n";
  const auto connections =
      dir.write("t.con.xml",
                R"(<connections><crossing node="C" edges="WC CW" priority="true"/></connections>)");
  const Net net = read_net(
      netconvert(dir, nodes, edges,
                 "--no-turnarounds true --connection-files '" + connections.string() + "'"));
  // The crossing is there, and the straight link yields to it (its response bit is set).
  bool has_crossing = false;
  for (const Edge& e : net.edges) {
    has_crossing = has_crossing || e.function == "crossing";
  }
  ASSERT_TRUE(has_crossing);
  std::string error;
  try {
    default_area(net, {"EC", "CW"});
  } catch (const core::Error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("must yield to other vehicles"), std::string::npos) << error;
  EXPECT_NE(error.find("it crosses C (priority)"), std::string::npos) << error;
  // The minor road still yields to the cars on the major road.
  EXPECT_EQ(default_area(net, {"SC", "CW"}), (std::vector<std::string>{"C"}));
}

}  // namespace
}  // namespace crossplan::road
