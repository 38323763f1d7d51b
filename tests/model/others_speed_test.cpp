// The others' IDM desired speed: the lane speed limit at their position (issue 8 item 1), with
// model.others_v_des_per_lane = 0 restoring one constant per path.
#include <gtest/gtest.h>

#include <filesystem>

#include "crossplan/model/belief.hpp"
#include "crossplan/model/intersection_model.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "model/support/measured_on_line.hpp"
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

// crossing_with_lane_speeds with a link that must yield at 95 m on path 1, visible from 4.5 m.
road::PathSet crossing_with_minor_link() {
  road::PathSet paths = crossing_with_lane_speeds();
  paths.paths[1].minor_links = {{95.0, 4.5}};
  return paths;
}

// Noise-free, the lanes' limits from the front and the minor-link approach; cap_as_sumo as given.
ModelConfig minor_link_config(int cap_as_sumo) {
  ModelConfig config = testing::noise_free_config();
  config.others_speed_cap = 1;
  config.others_minor_link_approach = 1;
  config.others_cap_as_sumo = cap_as_sumo;
  return config;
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

// The profile at the vehicle's centre (model.others_speed_cap = 0; the default 1 applies it from
// the front: WithSumosRulesTheLimitsHoldFromTheFront).
TEST(OthersSpeed, SlowsBeforeASlowerLaneAtTheComfortableDeceleration) {
  ModelConfig config = testing::noise_free_config();
  config.others_speed_cap = 0;
  const IntersectionModel model(crossing_with_lane_speeds(), 0, config);
  const double b = 4.5;  // |others_a_min_mps2|
  for (double d = 0.5; d < 20.0; d += 0.5) {
    const double expected = std::min(kApproach_mps, std::sqrt(kTurn_mps * kTurn_mps + 2 * b * d));
    EXPECT_NEAR(model.others_v_des(1, 95.0 - d), expected, 0.35) << "d = " << d;
  }
  EXPECT_LT(model.other_mean_accel_mps2(lone_car(90.0, kApproach_mps), 0), -1.0);
}

// SUMO's speed rules (model.others_speed_cap = 1): the limits hold from where the front (half a
// default length ahead of the centre) reaches them.
TEST(OthersSpeed, WithSumosRulesTheLimitsHoldFromTheFront) {
  ModelConfig config = testing::noise_free_config();
  config.others_speed_cap = 1;
  const IntersectionModel model(crossing_with_lane_speeds(), 0, config);
  const double b = 4.5;
  const double front = 2.5;
  for (double d = 0.5; d < 20.0; d += 0.5) {
    const double to_lane = std::max(0.0, d - front);
    const double expected =
        std::min(kApproach_mps, std::sqrt(kTurn_mps * kTurn_mps + 2 * b * to_lane));
    EXPECT_NEAR(model.others_v_des(1, 95.0 - d), expected, 0.35) << "d = " << d;
  }
}

// A car that brakes for the slower lane as SUMO's drivers do (on the ramp, at its decel) is
// predicted to brake so (others_speed_cap): the IDM alone, which takes v_des as a wish, predicts
// a fraction of it (it needs v = 1.29 v_des to brake at 4.5 m/s²).
TEST(OthersSpeed, OnTheRampItBrakesAtItsDecel) {
  const double b = 4.5;
  ModelConfig config = testing::noise_free_config();
  config.others_speed_cap = 1;
  const IntersectionModel model(crossing_with_lane_speeds(), 0, config);
  config.others_speed_cap = 0;
  const IntersectionModel lagging(crossing_with_lane_speeds(), 0, config);
  for (const double p : {80.0, 84.0, 88.0}) {
    const double v = model.others_v_des(1, p);
    ASSERT_LT(v, kApproach_mps - 1.0) << "p = " << p;
    EXPECT_NEAR(model.other_mean_accel_mps2(lone_car(p, v), 0), -b, 0.6) << "p = " << p;
    EXPECT_GT(lagging.other_mean_accel_mps2(lone_car(p, v), 0), -1.5) << "p = " << p;
  }
}

// Before a link that must yield, SUMO's drivers go no faster than lets them stop at it, until
// their front is within its visibility distance (4.5 m); then they may speed up again.
TEST(OthersSpeed, ApproachesAMinorLinkSoAsToStopAtIt) {
  const road::PathSet paths = crossing_with_minor_link();
  const double b = 4.5;
  const double front = 2.5;
  const ModelConfig config = minor_link_config(0);
  const IntersectionModel model(paths, 0, config);
  for (double d = 8.0; d < 30.0; d += 0.5) {  // front more than 4.5 m before the link
    const double expected = std::min(kApproach_mps, std::sqrt(2 * b * (d - front)));
    EXPECT_NEAR(model.others_v_des(1, 95.0 - d), expected, 0.35) << "d = " << d;
  }
  EXPECT_NEAR(model.others_v_des(1, 95.0 - 7.0), std::sqrt(2 * b * 4.5), 0.35);
  ModelConfig off = config;
  off.others_minor_link_approach = 0;
  const IntersectionModel old(paths, 0, off);
  EXPECT_DOUBLE_EQ(old.others_v_des(1, 95.0 - 20.0), kApproach_mps);
  // Within the visibility distance only the lanes' limits hold (the ramp to the 7 m/s lane).
  EXPECT_DOUBLE_EQ(model.others_v_des(1, 95.0 - 6.0), old.others_v_des(1, 95.0 - 6.0));
}

// A driver's speed factor scales the lanes' limits, not the stop envelope before a minor link
// (SUMO: speedFactor multiplies the lane speed; the stop speed for the link does not depend on
// it): a fast driver (factor 1.1) at the envelope brakes there as a driver at the limit does.
// Scaled, the fast driver's particles braked 4.5 m later than SUMO's (town-116: car 115 at
// 14.3 m/s, factor ~1.03, lost its true path to the path class whose particles happened to carry
// the lower factors).
TEST(OthersSpeed, TheMinorLinkEnvelopeIsTheSameForEveryDriver) {
  const road::PathSet paths = crossing_with_minor_link();
  const double b = 4.5;
  const double front = 2.5;
  const ModelConfig config = minor_link_config(1);
  const IntersectionModel model(paths, 0, config);
  const double fast = 1.1;
  EXPECT_DOUBLE_EQ(model.others_v_des(1, 20.0, fast), fast * kApproach_mps);
  for (double d = 8.0; d < 20.0; d += 0.5) {  // on the envelope, below both drivers' limits
    const double envelope = std::sqrt(2 * b * (d - front));
    EXPECT_NEAR(model.others_v_des(1, 95.0 - d, fast), envelope, 0.35) << "d = " << d;
    EXPECT_DOUBLE_EQ(model.others_v_des(1, 95.0 - d, fast), model.others_v_des(1, 95.0 - d))
        << "d = " << d;
  }
  for (const double d : {14.0, 17.0, 20.0}) {
    State s = lone_car(95.0 - d, std::sqrt(2 * b * (d - front)));
    const double at_limit = model.other_mean_accel_mps2(s, 0);
    s.others[0].speed_factor = static_cast<float>(fast);
    EXPECT_LT(at_limit, -3.0) << "d = " << d;
    EXPECT_NEAR(model.other_mean_accel_mps2(s, 0), at_limit, 0.1) << "d = " << d;
  }
}

// SUMO's driver brakes along the envelope up to the visibility point and only then speeds up,
// at 0.1 s steps: a car that reaches that point within the model's step (0.5 s) is predicted to
// arrive there at the envelope's speed, not to stop braking because the position one step on is
// past it (town-116: car 115 measured at 6.3 m/s where every path but the slow U-turn predicted
// about 8, and the U-turn took P = 0.68).
TEST(OthersSpeed, KeepsBrakingForAMinorLinkUpToItsVisibilityPointWithinTheStep) {
  const road::PathSet paths = crossing_with_minor_link();
  const double b = 4.5;
  const double front = 2.5;
  const ModelConfig config = minor_link_config(1);
  ASSERT_DOUBLE_EQ(config.dt_s, 0.5);
  const IntersectionModel model(paths, 0, config);
  const double visible_at = 95.0 - 4.5 - front;  // the centre's position there
  const double v_visible = std::sqrt(2 * b * 4.5);
  for (const double before : {2.0, 3.0, 3.5}) {  // reached within the step
    const double p = visible_at - before;
    const double v = std::sqrt(2 * b * (95.0 - front - p));
    const double a = model.other_mean_accel_mps2(lone_car(p, v), 0);
    // About the envelope's speed at the visibility point, plus a_max over what is left of the
    // step once it is there (at most 0.5 s - the time to brake there).
    const double braking_s = (v - v_visible) / b;
    const double expected = v_visible + config.others_a_max_mps2 * (config.dt_s - braking_s);
    EXPECT_NEAR(v + a * config.dt_s, expected, 0.4) << "before = " << before;
    EXPECT_LT(a, -1.0) << "before = " << before;
  }
  // model.others_cap_as_sumo = 0: the cap read one step on, past the point: no braking.
  const IntersectionModel old(paths, 0, minor_link_config(0));
  const double p = visible_at - 3.0;
  EXPECT_GT(old.other_mean_accel_mps2(lone_car(p, std::sqrt(2 * b * (95.0 - front - p))), 0), -0.5);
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
    belief.update(90.0, 0.0, 0.0, {testing::measured_on_line(line, "approach", p, kApproach_mps)},
                  rng);
    ASSERT_EQ(belief.tracked_ids().size(), 1u) << "step " << k;
    rebuilt += belief.last_update().rebuilt;
  }
  EXPECT_EQ(rebuilt, 0);
}

// A driver cruising below the road's limit (SUMO's speedFactor 0.9: 9 m/s on a 10 m/s road)
// behind nobody: with the drivers' speed factors in the particles the belief learns to predict
// it holding its speed; with every driver at the limit (others_speed_factor_sd = 0) the IDM
// predicts it to accelerate at ~0.9 m/s² at every step (0.45 m/s per step, against a velocity
// noise of 0.1 m/s).
TEST(OthersSpeed, BeliefLearnsADriverCruisingBelowTheLimit) {
  const road::PathSet paths = testing::crossing_paths();  // 10 m/s, no lane speeds
  const auto predicted_accel = [&](double sd) {
    ModelConfig config;  // Table 1, σ_ω = 1
    config.others_speed_factor_sd = sd;
    const IntersectionModel model(paths, 1, config);  // the ego stands at the start of S>N
    Belief belief(model, 300);
    core::Rng rng(11);
    const geometry::Path& line = paths.paths[0].centreline;
    const double v = 9.0;
    for (int k = 0; k < 20; ++k) {  // 0.5 s apart: W>E p = 5 .. 90.5 m
      const double p = 5.0 + v * config.dt_s * k;
      belief.update(0.0, 0.0, 0.0, {testing::measured_on_line(line, "cruise", p, v)}, rng);
    }
    double sum = 0.0;
    const std::vector<State> particles = belief.particles();
    for (const State& s : particles) {
      sum += model.other_mean_accel_mps2(s, 0);
    }
    return sum / static_cast<double>(particles.size());
  };
  EXPECT_LT(std::abs(predicted_accel(0.1)), 0.3);
  EXPECT_GT(predicted_accel(0.0), 0.6);
}

// A driver the model misjudged for a while is followed again. Here it holds 10.8 m/s on a 10 m/s
// road for 5 s (the filter keeps the particles whose speed factor is near 1.08: every slower one
// predicts braking), then slows to 9 m/s and holds that. With others_speed_factor_jitter_sd the
// further copies of resampled particles get their factor moved, so the filter finds the driver's
// new factor and predicts it holding its speed; without it the factors are those the particles
// drew at first sight, thinned to the ones near 1.08, and the IDM predicts it to accelerate back
// to 10.8 m/s (generated tee net 1 seed 102: a factor of 1.19 on the approach, fixed from then
// on, had a left-turner accelerating through its turn and leaving the ego's lane a metre early).
TEST(OthersSpeed, BeliefFollowsADriverWhoseSpeedItMisjudged) {
  const road::PathSet paths = testing::crossing_paths();  // 10 m/s, no lane speeds
  const auto predicted_accel = [&](double jitter_sd) {
    ModelConfig config;  // Table 1, σ_ω = 1, speed factors N(1, 0.1²)
    config.others_speed_factor_jitter_sd = jitter_sd;
    const IntersectionModel model(paths, 1, config);  // the ego stands at the start of S>N
    Belief belief(model, 300);
    core::Rng rng(5);
    const geometry::Path& line = paths.paths[0].centreline;
    double p = 5.0;
    double v = 10.8;
    for (int k = 0; k < 34; ++k) {  // 0.5 s apart
      belief.update(0.0, 0.0, 0.0, {testing::measured_on_line(line, "driver", p, v)}, rng);
      const double next_v = k < 10 ? 10.8 : std::max(9.0, v - 1.0 * config.dt_s);
      p += 0.5 * (v + next_v) * config.dt_s;
      v = next_v;
    }
    double sum = 0.0;
    const std::vector<State> particles = belief.particles();
    for (const State& s : particles) {
      sum += model.other_mean_accel_mps2(s, 0);
    }
    return sum / static_cast<double>(particles.size());
  };
  EXPECT_LT(std::abs(predicted_accel(0.05)), 0.4);  // 0.05-0.31 over rng seeds 1-12
  EXPECT_GT(predicted_accel(0.0), 0.8);             // 1.02-1.35
}

}  // namespace
}  // namespace crossplan::model
