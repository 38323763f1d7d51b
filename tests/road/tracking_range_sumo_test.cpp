// The tracking range (road/tracking_range.hpp) on a net netconvert builds: 19.4 m/s major roads.
#include "crossplan/road/tracking_range.hpp"

#include <gtest/gtest.h>

#include "crossplan/core/error.hpp"
#include "crossplan/road/build.hpp"
#include "support/nets.hpp"

namespace crossplan::road {
namespace {

// A priority cross: the major road W-E at 19.4 m/s (70 km/h) with 400 m arms, the minor road
// S-N at 13.89 m/s with 150 m arms.
const char* kNodes = R"(<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="W" x="-400" y="0" type="dead_end"/>
  <node id="E" x="400" y="0" type="dead_end"/>
  <node id="S" x="0" y="-150" type="dead_end"/>
  <node id="N" x="0" y="150" type="dead_end"/>
</nodes>)";
const char* kEdges = R"(<edges>
  <edge id="WC" from="W" to="C" priority="2" numLanes="1" speed="19.4"/>
  <edge id="CW" from="C" to="W" priority="2" numLanes="1" speed="19.4"/>
  <edge id="EC" from="E" to="C" priority="2" numLanes="1" speed="19.4"/>
  <edge id="CE" from="C" to="E" priority="2" numLanes="1" speed="19.4"/>
  <edge id="SC" from="S" to="C" priority="1" numLanes="1" speed="13.89"/>
  <edge id="CS" from="C" to="S" priority="1" numLanes="1" speed="13.89"/>
  <edge id="NC" from="N" to="C" priority="1" numLanes="1" speed="13.89"/>
  <edge id="CN" from="C" to="N" priority="1" numLanes="1" speed="13.89"/>
</edges>)";

TEST(TrackingRangeSumo, MajorRoadVehiclesAreTrackedBeforeTheEgoMustBrake) {
  testing::TempDir dir("tracking_range");
  const Net net = read_net(testing::netconvert(dir, kNodes, kEdges, "--no-turnarounds true"));
  const double v = area_speed_limit_mps(net, {"C"});
  EXPECT_DOUBLE_EQ(v, 19.4);

  // The paper's planner: N = 5 steps of 0.5 s, the ego brakes at most at 2 m/s².
  const double lookahead_s = 2.5;
  const double decel = 2.0;
  const double range = tracking_range_m(v, decel, lookahead_s);
  // Closed form: a major-road car at 19.4 m/s first tracked `range` before the junction reaches
  // it after range / v s. An ego approaching at 19.4 m/s needs v / b = 9.7 s to stop; the planner
  // sees consequences lookahead_s ahead. So range / v must be >= lookahead + v / b.
  EXPECT_GE(range / v, lookahead_s + v / decel - 1e-9);
  EXPECT_NEAR(range, 19.4 * (2.5 + 9.7), 1e-9);  // 236.68 m, far beyond the old 50 m run-in

  // Built with that run-in, every major-road path covers it (the arms are long enough).
  BuildOptions options;
  options.run_in_m = range;
  const PathSet set = build_path_set(net, {"C"}, options);
  int major = 0;
  for (const RoadPath& path : set.paths) {
    if (path.from_edge == "WC" || path.from_edge == "EC") {
      EXPECT_NEAR(path.area_entry_m, range, 0.5) << path.id;
      ++major;
    }
  }
  EXPECT_EQ(major, 6);
}

TEST(TrackingRangeSumo, Errors) {
  testing::TempDir dir("tracking_range_errors");
  const Net net = read_net(testing::netconvert(dir, kNodes, kEdges, "--no-turnarounds true"));
  EXPECT_THROW(area_speed_limit_mps(net, {"nowhere"}), core::Error);
  EXPECT_THROW(tracking_range_m(0.0, 2.0, 2.5), core::Error);
  EXPECT_THROW(tracking_range_m(10.0, -2.0, 2.5), core::Error);
  EXPECT_THROW(tracking_range_m(10.0, 2.0, 0.0), core::Error);
}

}  // namespace
}  // namespace crossplan::road
