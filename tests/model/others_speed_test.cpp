// The others' IDM desired speed: the lane speed limit at their position (issue 8 item 1), with
// model.others_v_des_per_lane = 0 restoring one constant per path.
#include <gtest/gtest.h>

#include <filesystem>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kApproach_mps = 13.9;
constexpr double kTurn_mps = 7.0;

// The crossing with lanes on path 1 (S>N): approach [0, 95) at 13.9 m/s, the junction's internal
// lane [95, 105) at 7 m/s, exit at 13.9 m/s; its lowest limit (speed_limit_mps) is 7 m/s.
road::PathSet crossing_with_lane_speeds() {
  road::PathSet paths = testing::crossing_paths();
  road::RoadPath& p = paths.paths[1];
  p.lanes = {"S_in_0", ":C_0_0", "N_out_0"};
  p.lane_start_m = {0.0, 95.0, 105.0};
  p.lane_speed_mps = {kApproach_mps, kTurn_mps, kApproach_mps};
  p.speed_limit_mps = kTurn_mps;
  return paths;
}

State lone_car(double p_m, double v_mps) {
  State s;
  s.ego_p_m = 0.0;  // far from the crossing, standing
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = p_m;
  s.others[0].v_mps = v_mps;
  return s;
}

TEST(OthersSpeed, LoneCarAtItsLanesLimitOnTheRunInKeepsItsSpeed) {
  const IntersectionModel model(crossing_with_lane_speeds(), 0, testing::noise_free_config());
  EXPECT_DOUBLE_EQ(model.others_v_des(1, 20.0), kApproach_mps);
  EXPECT_DOUBLE_EQ(model.others_v_des(1, 100.0), kTurn_mps);
  EXPECT_DOUBLE_EQ(model.others_v_des(1, 150.0), kApproach_mps);
  EXPECT_LT(std::abs(model.other_mean_accel_mps2(lone_car(20.0, kApproach_mps), 0)), 0.5);
  EXPECT_LT(std::abs(model.other_mean_accel_mps2(lone_car(150.0, kApproach_mps), 0)), 0.5);
  // The old rule: the path's lowest limit everywhere, so the same car "brakes" at -9 m/s².
  ModelConfig old = testing::noise_free_config();
  old.others_v_des_per_lane = 0;
  const IntersectionModel paper(crossing_with_lane_speeds(), 0, old);
  EXPECT_DOUBLE_EQ(paper.others_v_des(1, 20.0), kTurn_mps);
  EXPECT_LT(paper.other_mean_accel_mps2(lone_car(20.0, kApproach_mps), 0), -5.0);
}

TEST(OthersSpeed, SlowsBeforeASlowerLaneAtTheComfortableDeceleration) {
  const IntersectionModel model(crossing_with_lane_speeds(), 0, testing::noise_free_config());
  const double b = 4.5;  // |others_a_min_mps2|
  for (double d = 0.5; d < 20.0; d += 0.5) {
    const double expected = std::min(kApproach_mps, std::sqrt(kTurn_mps * kTurn_mps + 2 * b * d));
    EXPECT_NEAR(model.others_v_des(1, 95.0 - d), expected, 0.35) << "d = " << d;
  }
  EXPECT_LT(model.other_mean_accel_mps2(lone_car(90.0, kApproach_mps), 0), -1.0);
}

TEST(OthersSpeed, RoundaboutApproachAtItsLimit) {
  const auto net = road::read_net(std::filesystem::path(CROSSPLAN_SOURCE_DIR) /
                                  "sumo_scenarios/roundabout/roundabout.net.xml");
  const road::PathSet paths = road::build_path_set(net, {"rE", "rN", "rW", "rS"});
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  for (int k = 0; k < model.num_paths(); ++k) {
    const road::RoadPath& path = paths.paths[static_cast<std::size_t>(k)];
    State s = lone_car(5.0, path.lane_speed_mps.front());
    s.others[0].path = k;
    EXPECT_LT(std::abs(model.other_mean_accel_mps2(s, 0)), 0.5) << path.id;
  }
}

TEST(OthersSpeed, FilterFollowsAConstantSpeedApproachWithoutRebuilding) {
  const road::PathSet paths = crossing_with_lane_speeds();
  ModelConfig config;  // Table 1, σ_ω = 1
  const IntersectionModel model(paths, 0, config);
  Belief belief(model, 300);
  core::Rng rng(11);
  const geometry::Path& line = paths.paths[1].centreline;
  int rebuilt = 0;
  for (int k = 0; k < 12; ++k) {  // 0.5 s apart: p = 5 .. 81.5 m, all before the slowdown
    const double p = 5.0 + kApproach_mps * config.dt_s * k;
    VehicleMeasurement z;
    z.id = "approach";
    z.position_m = line.position(p);
    z.heading = line.heading(p);
    z.velocity_mps = kApproach_mps * z.heading;
    belief.update(90.0, 0.0, 0.0, {z}, rng);
    ASSERT_EQ(belief.tracked_ids().size(), 1u) << "step " << k;
    rebuilt += belief.last_update().rebuilt;
  }
  EXPECT_EQ(rebuilt, 0);
}

}  // namespace
}  // namespace crossplan::model
