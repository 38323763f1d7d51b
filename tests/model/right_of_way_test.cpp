// Right of way towards the ego and the courtesy cost (issue 8 item 7; DESIGN.md § The POMDP).
#include <gtest/gtest.h>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// The crossing (zone [98.4, 101.6] on both paths; path 1 "S>N" has priority): the ego on
// `ego_path` standing in the middle of the zone, the other on the other path 15 m before it.
State ego_in_the_crossing(int other_path) {
  State s;
  s.ego_p_m = 100.0;
  s.num_others = 1;
  s.others[0].path = other_path;
  s.others[0].p_m = 80.0;
  s.others[0].v_mps = 10.0;
  return s;
}

TEST(RightOfWay, PriorityVehicleDoesNotYieldToAnEgoInTheCrossing) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, testing::noise_free_config());  // the ego yields (path 0)
  const State s = ego_in_the_crossing(1);
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  EXPECT_GT(model.other_mean_accel_mps2(s, 0), -0.5);  // it keeps going ...
  core::Rng rng(1);
  State t = s;
  bool crashed = false;
  for (int k = 0; k < 6 && !crashed; ++k) {  // ... into the standing ego: the model sees a crash
    const auto r = model.step(t, 2, rng);
    crashed = r.next_state.crashed;
    t = r.next_state;
  }
  EXPECT_TRUE(crashed);
  // The old rule: it stops for the ego.
  ModelConfig old = testing::noise_free_config();
  old.priority_ignores_ego = 0;
  const IntersectionModel yields(paths, 0, old);
  const auto lead = yields.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
}

TEST(RightOfWay, YieldingVehicleStillWaitsForAPriorityEgo) {
  const IntersectionModel model(testing::crossing_paths(), 1,
                                testing::noise_free_config());  // the ego has priority
  const auto lead = model.find_lead(ego_in_the_crossing(0), 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, 98.4 - 82.5, 1e-9);  // its front to the zone start
  EXPECT_LT(model.other_mean_accel_mps2(ego_in_the_crossing(0), 0), 0.0);
}

TEST(Courtesy, FollowerForcedToBrakeHardCostsReward) {
  // The ego stands 5 m (bumper to bumper) ahead of a car doing 10 m/s on the same path: its IDM
  // brakes at the -9 m/s² floor, 4.5 beyond its comfortable 4.5 m/s².
  const auto paths = testing::crossing_paths();
  State s;
  s.ego_p_m = 150.0;
  s.num_others = 1;
  s.others[0].path = 0;
  s.others[0].p_m = 140.0;
  s.others[0].v_mps = 10.0;
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  ASSERT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kEgo);
  ASSERT_FALSE(model.find_lead(s, 0).yielding);
  ASSERT_DOUBLE_EQ(model.other_mean_accel_mps2(s, 0), -9.0);
  core::Rng rng(2);
  const auto r = model.step(s, 2, rng);
  EXPECT_NEAR(r.next_state.courtesy_excess2, 4.5 * 4.5, 1e-9);
  ModelConfig off = testing::noise_free_config();
  off.r_courtesy = 0.0;
  const auto paper = IntersectionModel(paths, 0, off).step(s, 2, rng);
  EXPECT_NEAR(paper.reward - r.reward, 100.0 * 4.5 * 4.5, 1e-6);
  // A gentle follower (far behind) costs nothing.
  s.others[0].p_m = 60.0;
  EXPECT_EQ(model.step(s, 2, rng).next_state.courtesy_excess2, 0.0);
}

// SUMO's drivers wait for a foe already on the junction: with the priority path's lanes known
// (path 1 "S>N" enters junction C at 92 m, 6.4 m before the lanes overlap at 98.4 m), a yielding
// vehicle waits for a priority ego standing with its front 1 m into the junction, beyond
// priority_margin_m (3 m) before the zone. (Without the gap acceptance towards an approaching
// priority vehicle, others_yield_to_approaching, which would wait for this ego anyway.)
TEST(RightOfWay, YieldingVehicleWaitsForAPriorityEgoOnTheJunction) {
  road::PathSet paths = testing::crossing_paths();
  paths.paths[1].lanes = {"S_0", ":C_1_0", "N_0"};
  paths.paths[1].lane_start_m = {0.0, 92.0, 108.0};
  State s = ego_in_the_crossing(0);
  s.ego_p_m = 92.0 + 1.0 - 2.5;
  s.ego_v_mps = 0.0;
  ModelConfig base = testing::noise_free_config();
  base.others_yield_to_approaching = 0;
  ModelConfig config = base;
  config.priority_occupies_junction = 1;
  const IntersectionModel model(paths, 1, config);
  const auto lead = model.find_lead(s, 0);
  EXPECT_EQ(lead.vehicle, IntersectionModel::kEgo);
  EXPECT_TRUE(lead.yielding);
  EXPECT_NEAR(lead.gap_m, 98.4 - 82.5, 1e-9);
  // Its front still 0.5 m before the junction: not yet (nor with the margin alone, the default).
  s.ego_p_m = 92.0 - 0.5 - 2.5;
  EXPECT_EQ(model.find_lead(s, 0).vehicle, IntersectionModel::kNone);
  s.ego_p_m = 92.0 + 1.0 - 2.5;
  EXPECT_EQ(IntersectionModel(paths, 1, base).find_lead(s, 0).vehicle, IntersectionModel::kNone);
}

}  // namespace
}  // namespace crossplan::model
