// IntersectionModel::ego_yield_line_m and priority_arrival_s (the gap-acceptance baseline's view
// of right of way) on hand-built paths, against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// crossing_paths: zone [98.4, 101.6] on both paths, path 1 "S>N" has priority.
TEST(Yielding, CrossingYieldLineIsTheZoneStartOfTheYieldingPath) {
  const auto paths = testing::crossing_paths();
  EXPECT_DOUBLE_EQ(IntersectionModel(paths, 0, ModelConfig{}).ego_yield_line_m(), 98.4);
  EXPECT_TRUE(std::isinf(IntersectionModel(paths, 1, ModelConfig{}).ego_yield_line_m()));
}

TEST(Yielding, PriorityArrivalAtTheVehiclesSpeed) {
  const IntersectionModel model(testing::crossing_paths(), 0, ModelConfig{});
  // front at 72.5, 25.9 m before the zone at 10 m/s
  EXPECT_NEAR(model.priority_arrival_s(1, 70.0, 2.5, 10.0), 2.59, 1e-12);
  EXPECT_NEAR(model.priority_arrival_s(1, 70.0, 2.5, 5.0), 5.18, 1e-12);
  EXPECT_NEAR(model.priority_arrival_s(1, 70.0, 2.5, 0.0), 25.9, 1e-12);   // floored at 1 m/s
  EXPECT_EQ(model.priority_arrival_s(1, 97.0, 2.5, 10.0), 0.0);            // in the zone
  EXPECT_EQ(model.priority_arrival_s(1, 104.0, 2.5, 10.0), 0.0);           // rear at 101.5
  EXPECT_TRUE(std::isinf(model.priority_arrival_s(1, 104.2, 2.5, 10.0)));  // cleared it
  EXPECT_TRUE(std::isinf(model.priority_arrival_s(0, 50.0, 2.5, 10.0)));   // the ego's own path
  // With the ego on the priority path nobody has priority over it.
  const IntersectionModel priority_ego(testing::crossing_paths(), 1, ModelConfig{});
  EXPECT_TRUE(std::isinf(priority_ego.priority_arrival_s(0, 70.0, 2.5, 10.0)));
}

TEST(Yielding, MergeCountsUntilThePriorityVehicleReachesTheMerge) {
  road::PathSet paths = testing::merge_paths();
  const double ego_zone_start_m = paths.conflicts[0].b_from_m;
  EXPECT_TRUE(std::isinf(IntersectionModel(paths, 1, ModelConfig{}).ego_yield_line_m()));
  paths.conflicts[0].priority = road::Priority::kA;  // the straight road has priority
  const IntersectionModel model(paths, 1, ModelConfig{});
  EXPECT_DOUBLE_EQ(model.ego_yield_line_m(), ego_zone_start_m);
  EXPECT_NEAR(model.priority_arrival_s(0, 80.0, 2.5, 10.0), 2.55, 1e-12);  // (108 - 82.5) / 10
  // Once at the merge it is ahead of the merging ego: a leader, not a gap.
  EXPECT_TRUE(std::isinf(model.priority_arrival_s(0, 106.0, 2.5, 10.0)));
}

}  // namespace
}  // namespace crossplan::model
