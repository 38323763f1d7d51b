// IntersectionModel::relevance at a merge (relevance.cpp): a vehicle alongside the ego in the
// merge matters now, and a merge zone a vehicle has left does not make it "ahead" of the ego.
#include <gtest/gtest.h>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kHalfLength_m = 2.25;

// merge_paths: path 0 "W>E" (the ego's) [108, 200], path 1 "S>E" [103.708, 195.708].
TEST(Relevance, AVehicleAlongsideTheEgoInTheMergeMattersNow) {
  const auto paths = testing::merge_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  // Path 1 at 120 projects to 120 + (200 - 195.708) = 124.3 on the ego's path; the ego at 125.
  const auto r = model.relevance(1, 120.0, kHalfLength_m, 8.0, 125.0, 8.0);
  EXPECT_EQ(r.time_s, 0.0);
}

// On a ring a path can share lanes with the ego's twice: where it enters the ring (lanes the ego
// drives later) and where the ego enters (lanes it drives later). Modelled here by a second merge
// zone early on path 1 ([10, 40]) matched to late ego lanes ([160, 190]). A vehicle at 60 on path
// 1 has left those lanes: they must not put it 140 m ahead of the ego.
TEST(Relevance, AMergeZoneTheVehicleHasLeftDoesNotPutItAheadOfTheEgo) {
  auto paths = testing::merge_paths();
  road::Conflict early = paths.conflicts[0];
  early.a_from_m = 160.0;
  early.a_to_m = 190.0;
  early.b_from_m = 10.0;
  early.b_to_m = 40.0;
  paths.conflicts.push_back(early);
  const IntersectionModel model(paths, 0, ModelConfig{});
  const auto r = model.relevance(1, 60.0, kHalfLength_m, 8.0, 50.0, 8.0);
  EXPECT_EQ(r.gap_m, kNoLead);
  // Still relevant through the real merge ahead of it: time to reach 103.708 from 60.
  EXPECT_GT(r.time_s, 0.0);
  EXPECT_LT(r.time_s, 10.0);
}

}  // namespace
}  // namespace crossplan::model
