// Observation model: mean, noise, likelihood (Mahalanobis) and the tree's discrete key.
#include <gtest/gtest.h>

#include <cmath>
#include <unordered_set>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/model/observation_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

OtherVehicle on_fork_turn(double p, double v) {
  OtherVehicle o;
  o.path = 1;
  o.p_m = p;
  o.v_mps = v;
  return o;
}

TEST(Observation, MeanIsPathPositionVelocityHeading) {
  const auto paths = testing::fork_paths();
  ModelConfig centreline;
  centreline.sumo_bodies = 0;  // the paper's pose: the box centred on the centreline, tangent to it
  const IntersectionModel model(paths, 2, centreline);
  const OtherVehicle v = on_fork_turn(100.0, 6.0);
  const auto z = model.expected_observation(v);
  const auto& line = paths.paths[1].centreline;
  // The model's table interpolates linearly between samples 0.5 m apart: on the 15 m radius
  // the chord error is at most 0.5² / (8 * 15) = 2.1 mm.
  EXPECT_NEAR(z.x_m, line.position(100.0).x(), 2.2e-3);
  EXPECT_NEAR(z.y_m, line.position(100.0).y(), 2.2e-3);
  EXPECT_NEAR(z.vx_mps, 6.0 * line.heading(100.0).x(), 1e-3);
  EXPECT_NEAR(z.vy_mps, 6.0 * line.heading(100.0).y(), 1e-3);
  EXPECT_NEAR(z.hx, line.heading(100.0).x(), 1e-3);
  EXPECT_TRUE(z.present);
}

// With model.sumo_bodies = 1 the mean is the vehicle's body as SUMO places it (body_pose): the
// midpoint of the chord from its back to its front on the path, pointing along the chord. On the
// fork's 15 m radius that centre lies 5² / (8 * 15) = 0.21 m inside the centreline (the paper's
// φ(p), which SUMO's measured centre of a 5 m car in that turn never is).
TEST(Observation, MeanIsTheBodysPositionVelocityHeading) {
  const auto paths = testing::fork_paths();
  ModelConfig config;
  config.sumo_bodies = 1;
  const IntersectionModel model(paths, 2, config);
  const OtherVehicle v = on_fork_turn(100.0, 6.0);
  const auto z = model.expected_observation(v);
  const auto& line = paths.paths[1].centreline;
  const core::Vec2 front = line.position(100.0 + 2.5);
  const core::Vec2 back = line.position(100.0 - 2.5);
  const core::Vec2 centre = 0.5 * (front + back);
  const core::Vec2 chord = (front - back).normalized();
  // The model's table interpolates linearly between samples 0.5 m apart: on the 15 m radius
  // the chord error is at most 0.5² / (8 * 15) = 2.1 mm.
  EXPECT_NEAR(z.x_m, centre.x(), 2.2e-3);
  EXPECT_NEAR(z.y_m, centre.y(), 2.2e-3);
  EXPECT_GT((line.position(100.0) - centre).norm(), 0.19);
  EXPECT_NEAR(z.vx_mps, 6.0 * chord.x(), 1e-3);
  EXPECT_NEAR(z.vy_mps, 6.0 * chord.y(), 1e-3);
  EXPECT_NEAR(z.hx, chord.x(), 1e-3);
  EXPECT_NEAR(z.hy, chord.y(), 1e-3);
  EXPECT_TRUE(z.present);
}

TEST(Observation, NoiseHasCovarianceR) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  State s;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = 50.0;  // (0, -50), heading +y
  s.others[0].v_mps = 5.0;
  core::Rng rng(17);
  const int n = 20000;
  double sx = 0.0, sxx = 0.0, svy = 0.0, svyy = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto z = model.observe(s, rng).others[0];
    sx += z.x_m;
    sxx += static_cast<double>(z.x_m) * z.x_m;
    svy += z.vy_mps;
    svyy += static_cast<double>(z.vy_mps) * z.vy_mps;
    ASSERT_EQ(z.hy, 1.0f);  // zero heading variance: noise-free
  }
  EXPECT_NEAR(sx / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sxx / n), 0.1, 0.003);
  EXPECT_NEAR(svy / n, 5.0, 0.005);
  EXPECT_NEAR(std::sqrt(svyy / n - (svy / n) * (svy / n)), 0.1, 0.003);
}

TEST(Observation, MahalanobisLeavesZeroVarianceOut) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});
  OtherVehicle v;
  v.path = 1;
  v.p_m = 50.0;
  v.v_mps = 5.0;
  VehicleMeasurement z;
  z.position_m = {0.3, -50.0 + 0.4};  // 0.5 m off
  z.velocity_mps = {0.0, 5.2};        // 0.2 m/s off
  z.heading = {1.0, 0.0};             // 90° off, but R_heading = 0: ignored
  EXPECT_NEAR(model.mahalanobis2(z, v), 0.25 / 0.01 + 0.04 / 0.01, 1e-9);
  ModelConfig c;
  c.r_heading = 0.5;
  const IntersectionModel with_heading(paths, 0, c);
  EXPECT_NEAR(with_heading.mahalanobis2(z, v), 25.0 + 4.0 + 2.0 / 0.5, 1e-9);
}

TEST(Observation, KeyBinsPositionAndSpeed) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});  // 3 m cells, 2 m/s bins
  Observation a;
  a.num_others = 1;
  a.others[0] = {0.2f, -50.2f, 0.0f, 5.1f, 0.0f, 1.0f, true};
  Observation b = a;
  b.others[0].y_m = -50.3f;  // same cell
  b.others[0].vy_mps = 5.3f;
  EXPECT_EQ(model.observation_key(a), model.observation_key(b));
  b.others[0].y_m = -53.5f;  // next cell
  EXPECT_NE(model.observation_key(a), model.observation_key(b));
  b = a;
  b.others[0].vy_mps = 6.5f;  // next speed bin
  EXPECT_NE(model.observation_key(a), model.observation_key(b));
  b = a;
  b.others[0].present = false;
  EXPECT_NE(model.observation_key(a), model.observation_key(b));
  // Branching is useful, not per sample: 1000 noisy observations of one state fall into few keys.
  State s;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = 50.0;
  s.others[0].v_mps = 5.0;
  core::Rng rng(3);
  std::unordered_set<ObservationKey> keys;
  for (int i = 0; i < 1000; ++i) {
    keys.insert(model.observation_key(model.observe(s, rng)));
  }
  EXPECT_LE(keys.size(), 8u);
}

// key_distance (approximate observation matching): the largest difference in cells over the
// vehicles' x cell, y cell and speed bin; a vehicle present in one key only is incomparable.
TEST(Observation, KeyDistanceIsTheLargestCellDifference) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, ModelConfig{});  // 3 m cells, 2 m/s bins
  Observation a;
  a.num_others = 2;
  a.others[0] = {0.25f, -50.25f, 0.0f, 5.1f, 0.0f, 1.0f, true};
  a.others[1] = {20.5f, 10.5f, 3.1f, 0.0f, 1.0f, 0.0f, true};
  const ObservationKey ka = model.observation_key(a);
  EXPECT_EQ(model.key_distance(ka, ka), 0.0);
  Observation b = a;
  b.others[0].y_m = -53.25f;  // one y cell (3 m)
  EXPECT_EQ(model.key_distance(ka, model.observation_key(b)), 1.0);
  b.others[1].x_m = 11.5f;  // three x cells below, on the other vehicle: the largest counts
  EXPECT_EQ(model.key_distance(ka, model.observation_key(b)), 3.0);
  EXPECT_EQ(model.key_distance(model.observation_key(b), ka), 3.0);
  b = a;
  b.others[1].vx_mps = 7.1f;  // speed bin 1 -> 3
  EXPECT_EQ(model.key_distance(ka, model.observation_key(b)), 2.0);
  b = a;
  b.others[1].present = false;
  EXPECT_TRUE(std::isinf(model.key_distance(ka, model.observation_key(b))));
  Observation fewer = a;
  fewer.num_others = 1;
  EXPECT_TRUE(std::isinf(model.key_distance(ka, model.observation_key(fewer))));
  Observation c = b;  // both without vehicle 1: only vehicle 0's cells count
  c.others[0].y_m = -53.25f;
  EXPECT_EQ(model.key_distance(model.observation_key(b), model.observation_key(c)), 1.0);
}

// The one observation model (observation_model.hpp): z - E[z] under R is χ² with one degree of
// freedom per measured component, and the noisy heading is a unit vector.
TEST(ObservationModel, MahalanobisOfNoiseIsChiSquaredAndHeadingIsUnit) {
  ModelConfig c;
  c.r_position_m2 = 0.04;
  c.r_velocity_m2ps2 = 0.25;
  c.r_heading = 0.0;
  const MeasurementNoise sd = MeasurementNoise::of(c);
  Kinematics truth;
  truth.position_m = {3.0, -4.0};
  truth.heading = core::Vec2(1.0, 1.0).normalized();
  truth.velocity_mps = 7.0 * truth.heading;
  core::Rng rng(5);
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const Kinematics z = measure(truth, sd, [&] { return rng.normal(); });
    sum += mahalanobis2(z, truth, c);
    ASSERT_EQ(z.heading, truth.heading);  // zero heading variance: exact
  }
  EXPECT_NEAR(sum / n, 4.0, 0.1);  // χ²(4): mean 4, sd of the mean sqrt(8 / n) = 0.02
  c.r_heading = 0.01;
  const MeasurementNoise with_heading = MeasurementNoise::of(c);
  for (int i = 0; i < 1000; ++i) {
    const Kinematics z = measure(truth, with_heading, [&] { return rng.normal(); });
    ASSERT_NEAR(z.heading.norm(), 1.0, 1e-12);
    ASSERT_NE(z.heading, truth.heading);
  }
}

}  // namespace
}  // namespace crossplan::model
