// road::junction_entry_m: where the SUMO junction a path position lies in begins.
#include <gtest/gtest.h>

#include "crossplan/road/path_set.hpp"

namespace crossplan::road {
namespace {

RoadPath bare_path() {
  return RoadPath{"W>E", "", "", {},  geometry::Path({{0.0, 0.0}, {100.0, 0.0}}), 10.0, 0.0,
                  0.0,   {}, {}, true};
}

RoadPath path_with_lanes() {
  RoadPath path = bare_path();
  path.lanes = {"W_0", ":C_0_0", ":C_0_1", "M_0", ":D_0_0", "E_0"};
  path.lane_start_m = {0.0, 50.0, 55.0, 62.0, 80.0, 90.0};
  return path;
}

TEST(JunctionEntry, IsTheStartOfTheRunOfInternalLanes) {
  const RoadPath path = path_with_lanes();
  EXPECT_EQ(junction_entry_m(path, 50.0), 50.0);
  EXPECT_EQ(junction_entry_m(path, 53.0), 50.0);
  EXPECT_EQ(junction_entry_m(path, 58.0), 50.0);  // second internal lane of the same junction
  EXPECT_EQ(junction_entry_m(path, 85.0), 80.0);  // the next junction
}

TEST(JunctionEntry, IsThePositionItselfOnANormalLane) {
  const RoadPath path = path_with_lanes();
  EXPECT_EQ(junction_entry_m(path, 10.0), 10.0);
  EXPECT_EQ(junction_entry_m(path, 62.0), 62.0);
  EXPECT_EQ(junction_entry_m(path, 95.0), 95.0);
  EXPECT_EQ(junction_entry_m(bare_path(), 42.0), 42.0);  // hand-built: no lanes
}

}  // namespace
}  // namespace crossplan::road
