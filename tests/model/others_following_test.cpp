// How the others follow a lead (ModelConfig::others_follow_krauss, default 0 for now; issue 8,
// generated roundabout5 net 5 seed 1): SUMO's drivers follow by Krauss' safe speed, and at τ = 1 s
// hold their speed 20 m behind a lead where the IDM brakes at about 1 m/s². The filter weights a
// vehicle's paths by how well each predicts its speed (σ_v = 0.1 m/s), so under the IDM a ring
// car holding its speed behind another was best fitted by the path that leaves the lead's lane
// first, its exit before the ego's entry (P = 0.97): the ego went, the car stayed on the ring and
// hit it.
#include <gtest/gtest.h>

#include <numbers>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/krauss.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

constexpr double kSpeed_mps = 10.0;  // the paths' limit: the free-road term is 0
constexpr double kSumoTau_s = 1.0;
// Follower to lead, centre to centre: a 13 m bumper gap, at which SUMO's driver (Euler steps of
// 0.1 s: v_safe = -b τ + sqrt((b τ)² + v_lead² + 2 b (gap - minGap)) = 10.15 m/s) holds 10 m/s.
constexpr double kCentres_m = 18.0;

// A lead and a follower on path 0 of the join-and-leave pair, both at the limit.
State lead_and_follower(double follower_p_m) {
  State s;
  s.num_others = 2;
  for (int i = 0; i < 2; ++i) {
    OtherVehicle& v = s.others[static_cast<std::size_t>(i)];
    v.path = 0;
    v.v_mps = kSpeed_mps;
    v.tau_s = static_cast<float>(kSumoTau_s);
  }
  s.others[0].p_m = follower_p_m + kCentres_m;
  s.others[1].p_m = follower_p_m;
  s.ego_p_m = 0.0;
  return s;
}

TEST(OthersFollowing, KraussHoldsTheSpeedWhereTheIdmBrakes) {
  const auto paths = testing::join_and_leave_paths();
  ModelConfig config = testing::noise_free_config();
  config.others_follow_krauss = 1;
  const State s = lead_and_follower(40.0);
  // Oracle: SUMO's Krauss condition, v' τ + v'² / (2 b) <= gap + v_lead² / (2 b) with SUMO's
  // minGap, holds at v' = v (the safe speed is above the limit): SUMO's driver keeps its speed.
  const double gap = kCentres_m - 5.0 - config.others_min_gap_m;
  const double b = std::abs(config.others_a_min_mps2);
  EXPECT_LE(kSpeed_mps * kSumoTau_s + kSpeed_mps * kSpeed_mps / (2.0 * b),
            gap + kSpeed_mps * kSpeed_mps / (2.0 * b));
  const IntersectionModel krauss(paths, 2, config);
  EXPECT_NEAR(krauss.other_mean_accel_mps2(s, 1), 0.0, 1e-9);
  config.others_follow_krauss = 0;
  const IntersectionModel idm(paths, 2, config);
  EXPECT_LT(idm.other_mean_accel_mps2(s, 1), -1.8);  // the IDM's s* = 1 + 10 m: ρ = -0.72
}

TEST(OthersFollowing, KraussBrakesForACloseLeadAndStopsAtAStopPoint) {
  ModelConfig config = testing::noise_free_config();
  const double b = std::abs(config.others_a_min_mps2);
  const double dt = config.dt_s;
  // Closing on a standing lead 15 m ahead at 10 m/s: the end speed v' leaves room to stop,
  // (v + v') dt / 2 + v' τ + v'² / (2 b) = gap.
  const double a = krauss_accel_mps2(15.0, 10.0, 0.0, b, 1.0, dt);
  const double v1 = 10.0 + a * dt;
  EXPECT_LT(a, 0.0);
  EXPECT_NEAR((10.0 + v1) * dt / 2.0 + v1 * 1.0 + v1 * v1 / (2.0 * b), 15.0, 1e-9);
  // A stop point 2 m ahead at 6 m/s: v' = 0 would travel 1.5 m, the rest to stop within it.
  const double stop = krauss_accel_mps2(2.0, 6.0, 0.0, b, 0.0, dt);
  const double v2 = 6.0 + stop * dt;
  EXPECT_NEAR((6.0 + v2) * dt / 2.0 + v2 * v2 / (2.0 * b), 2.0, 1e-9);
  // 1 m ahead at 6 m/s: it cannot, and brakes to stand at the point (6² / 2 = 18 m/s²).
  EXPECT_NEAR(krauss_accel_mps2(1.0, 6.0, 0.0, b, 0.0, dt), -18.0, 1e-9);
}

// The follower at x = -10 on the shared lane, its lead 18 m ahead past the point where path 1
// leaves: on path 0 it follows the lead, on path 1 it has none. Under Krauss both predict the
// same (it holds its speed), so its speed cannot tell the paths apart; under the IDM path 0
// predicts braking at 1.8 m/s², 0.9 m/s in a step against a velocity noise of 0.1 m/s, so a car
// holding its speed is "seen" to leave.
TEST(OthersFollowing, TheLeadDoesNotTellTheFollowersPathsApart) {
  const auto paths = testing::join_and_leave_paths();
  ModelConfig config = testing::noise_free_config();
  config.others_follow_krauss = 1;
  config.others_speed_factor_sd = 0.0;
  State s = lead_and_follower(90.0);
  State leaving = s;
  leaving.others[1].path = 1;
  leaving.others[1].p_m = 90.0 + 5.0 * std::numbers::pi + 40.0;  // the same point on path 1
  const IntersectionModel krauss(paths, 2, config);
  EXPECT_NEAR(krauss.other_mean_accel_mps2(s, 1), krauss.other_mean_accel_mps2(leaving, 1), 1e-9);
  config.others_follow_krauss = 0;
  const IntersectionModel idm(paths, 2, config);
  EXPECT_NEAR(idm.other_mean_accel_mps2(leaving, 1), 0.0, 1e-9);
  EXPECT_LT(idm.other_mean_accel_mps2(s, 1), -1.8);
}

// P(the follower leaves at x = 0) at its last update on the shared lane, the two cars measured
// on path 0 at the limit, 13 m apart (as SUMO's drivers hold it), noise-free.
double p_leaves_before_the_split(int others_follow_krauss, std::uint64_t seed) {
  const auto paths = testing::join_and_leave_paths();
  ModelConfig config;
  config.track_by_relevance = 0;  // the ego (path 2) is far away: track by distance
  config.others_follow_krauss = others_follow_krauss;
  config.others_speed_factor_sd = 0.0;  // every driver at the limit: the following alone decides
  const IntersectionModel model(paths, 2, config);
  Belief belief(model, 300);
  core::Rng rng(seed);
  const geometry::Path& line = paths.paths[0].centreline;
  const auto measured = [&](const char* id, double p) {
    VehicleMeasurement z;
    z.id = id;
    z.position_m = line.position(p);
    z.heading = line.heading(p);
    z.velocity_mps = kSpeed_mps * z.heading;
    z.tau_s = kSumoTau_s;
    return z;
  };
  double p_leaves = -1.0;
  for (double p = testing::kJoin_m + 10.0; p < testing::kLeave_m - 2.5;
       p += kSpeed_mps * config.dt_s) {
    belief.update(0.0, 0.0, 0.0, {measured("lead", p + kCentres_m), measured("follower", p)}, rng);
    p_leaves = belief.intention_probabilities("follower")[1];
  }
  return p_leaves;
}

// Over seeds, as the filter's Monte Carlo noise spreads each run's posterior (0.2-0.9 with
// Krauss, 8 seeds): with Krauss the mean stays at the prior, 1/2; with the IDM it is 0.9.
double mean_p_leaves(int others_follow_krauss) {
  constexpr int kSeeds = 8;
  double sum = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    sum += p_leaves_before_the_split(others_follow_krauss, seed);
  }
  return sum / kSeeds;
}

TEST(OthersFollowing, AFollowerHoldingItsGapKeepsBothPathsUntilTheSplit) {
  EXPECT_NEAR(mean_p_leaves(1), 0.5, 0.15);
  EXPECT_GT(mean_p_leaves(0), 0.8);  // the IDM: believed to leave
}

}  // namespace
}  // namespace crossplan::model
