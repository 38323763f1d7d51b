// The others' IDM time headway: each driver's own (SUMO's vType tau, read through the World),
// with model.others_tau_from_sumo = 1 (default 0: Table 1's τ for everyone) (issue 8: a SUMO driver
// following at 1-1.7 s was predicted to brake hard under τ = 2 s, and the filter rebuilt it).
#include <gtest/gtest.h>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/idm.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kSpeed_mps = 6.0;  // well below the path's v_des: the headway term decides
constexpr double kHeadway_s = 1.2;  // a SUMO platoon of tau = 1 s drivers
constexpr double kSumoTau_s = 1.0;

// A leader and its follower on path 1 (S>N of the synthetic crossing), far before the crossing.
State platoon(float follower_tau_s) {
  State s;
  s.num_others = 2;
  for (int i = 0; i < 2; ++i) {
    s.others[static_cast<std::size_t>(i)].path = 1;
    s.others[static_cast<std::size_t>(i)].v_mps = kSpeed_mps;
  }
  s.others[0].p_m = 40.0;
  s.others[1].p_m = 40.0 - s.others[0].length_m - kSpeed_mps * kHeadway_s;
  s.others[1].tau_s = follower_tau_s;
  return s;
}

TEST(OthersHeadway, AFollowerUsesItsOwnTimeHeadway) {
  const ModelConfig config = testing::idm_noise_free_config();
  const IntersectionModel model(testing::crossing_paths(), 0, config);
  const double gap = kSpeed_mps * kHeadway_s;
  const double v_des = model.others_v_des(1, 40.0 - 5.0 - gap);
  // Oracle: a_max ρ_IDM with the follower's τ (closed form, idm.hpp).
  IdmParameters own{config.others_a_max_mps2, config.others_a_min_mps2, kSumoTau_s, config.delta,
                    config.d_min_m};
  const double expected =
      config.others_a_max_mps2 * idm_rho(kSpeed_mps, v_des, gap, kSpeed_mps, own);
  EXPECT_NEAR(model.other_mean_accel_mps2(platoon(static_cast<float>(kSumoTau_s)), 1), expected,
              1e-9);
  EXPECT_GT(expected, -1.0);  // keeps its headway: no hard braking
  // τ unknown (0): Table 1's 2 s, under which the same follower "brakes hard".
  IdmParameters table1 = own;
  table1.tau_s = config.tau_s;
  const double braking =
      config.others_a_max_mps2 * idm_rho(kSpeed_mps, v_des, gap, kSpeed_mps, table1);
  EXPECT_NEAR(model.other_mean_accel_mps2(platoon(0.0f), 1), braking, 1e-9);
  EXPECT_LT(braking, -3.0);
}

// Feeds a constant-speed SUMO platoon (tau = 1 s) to the filter; returns how often the
// follower's particles were rebuilt, and checks what headway they carry.
int follower_rebuilds(const ModelConfig& config, float expected_tau_s) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, config);
  Belief belief(model, 300);
  core::Rng rng(11);
  const geometry::Path& line = paths.paths[1].centreline;
  int rebuilt = 0;
  for (int k = 0; k < 12; ++k) {
    std::vector<VehicleMeasurement> zs;
    for (int i = 0; i < 2; ++i) {
      const double p = 30.0 - i * (5.0 + kSpeed_mps * kHeadway_s) + kSpeed_mps * config.dt_s * k;
      VehicleMeasurement z;
      z.id = i == 0 ? "leader" : "follower";
      z.position_m = line.position(p);
      z.heading = line.heading(p);
      z.velocity_mps = kSpeed_mps * z.heading;
      z.tau_s = kSumoTau_s;
      zs.push_back(z);
    }
    belief.update(90.0, 0.0, 0.0, zs, rng);
    EXPECT_EQ(belief.tracked_ids().size(), 2u);
    rebuilt += belief.last_update().rebuilt;
    for (const State& s : belief.particles()) {
      for (int i = 0; i < s.num_others; ++i) {
        EXPECT_EQ(s.others[static_cast<std::size_t>(i)].tau_s, expected_tau_s);
      }
    }
  }
  return rebuilt;
}

TEST(OthersHeadway, TheFilterFollowsASumoPlatoonWithoutRebuilding) {
  ModelConfig config;  // Table 1, σ_ω = 1
  config.others_tau_from_sumo = 1;
  EXPECT_EQ(follower_rebuilds(config, static_cast<float>(kSumoTau_s)), 0);
  config.others_tau_from_sumo = 0;  // the paper's rule (default): τ = 2 s for every driver
  EXPECT_GT(follower_rebuilds(config, 0.0f), 0);
}

}  // namespace
}  // namespace crossplan::model
