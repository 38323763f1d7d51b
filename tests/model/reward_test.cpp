// Reward pieces, v_des from curvature, crash by boxes, goal, and step()'s composition.
#include "crossplan/model/reward.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/model/intersection_model.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

TEST(Reward, VelocityPieces) {
  EXPECT_DOUBLE_EQ(velocity_reward(10.0, 7.0, 100.0), -300.0);   // Δv = 3 >= 1: linear
  EXPECT_DOUBLE_EQ(velocity_reward(10.0, 9.0, 100.0), -100.0);   // Δv = 1: linear branch
  EXPECT_DOUBLE_EQ(velocity_reward(10.0, 9.5, 100.0), -25.0);    // Δv = 0.5: quadratic
  EXPECT_DOUBLE_EQ(velocity_reward(10.0, 12.0, 100.0), -400.0);  // Δv = -2: quadratic
  EXPECT_DOUBLE_EQ(velocity_reward(10.0, 10.0, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(acceleration_reward(-2.0, 1.0), -4.0);
  EXPECT_DOUBLE_EQ(acceleration_reward(0.0, 1.0), 0.0);
}

TEST(Reward, DesiredSpeedFromCurvature) {
  EXPECT_DOUBLE_EQ(desired_speed(0.0, 0.5, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(desired_speed(0.1, 0.5, 10.0), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(desired_speed(-0.1, 0.5, 10.0), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(desired_speed(0.001, 0.5, 10.0), 10.0);
  // On the fork's 15 m right turn (ego path 1): sqrt(0.5 * 15).
  const IntersectionModel model(testing::fork_paths(), 1, ModelConfig{});
  EXPECT_NEAR(model.v_des(90.0 + 0.5 * 15.0 * std::acos(-1.0) * 0.5), std::sqrt(7.5), 0.02);
  EXPECT_NEAR(model.v_des(40.0), 10.0, 1e-9);
}

ModelConfig quiet_config() {
  ModelConfig c;
  c.sigma_omega_mps2 = 0.0;
  c.r_position_m2 = 0.0;
  c.r_velocity_m2ps2 = 0.0;
  return c;
}

State crossing_state(double ego_p, double other_p) {
  State s;
  s.ego_p_m = ego_p;
  s.num_others = 1;
  s.others[0].path = 1;
  s.others[0].p_m = other_p;
  s.others[0].length_m = 5.0f;
  s.others[0].width_m = 2.0f;  // exact in float
  return s;
}

TEST(Crash, BoxesThatTouchOrJustMiss) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet_config());
  // Ego spans x in [p - 102.5, p - 97.5], |y| <= 0.9; the other (on x = 0, heading north) spans
  // |x| <= 1, y in [q - 102.5, q - 97.5].
  EXPECT_TRUE(model.crashed(crossing_state(96.5, 100.0)));          // ego front at x = -1: touch
  EXPECT_FALSE(model.crashed(crossing_state(96.5 - 1e-6, 100.0)));  // 1 µm short
  EXPECT_TRUE(model.crashed(crossing_state(100.0, 96.6 + 1e-9)));   // other front at y = -0.9
  EXPECT_FALSE(model.crashed(crossing_state(100.0, 96.6 - 1e-3)));
  EXPECT_TRUE(model.crashed(crossing_state(100.0, 100.0)));
  EXPECT_FALSE(model.crashed(crossing_state(50.0, 100.0)));
  State gone = crossing_state(100.0, 100.0);
  gone.others[0].active = false;
  EXPECT_FALSE(model.crashed(gone));
  EXPECT_EQ(model.crash_reward(crossing_state(100.0, 100.0)), -10000.0);
}

TEST(Crash, StepIsTerminalWithCrashReward) {
  ModelConfig c = quiet_config();
  c.crash_checks_per_step = 1;
  const IntersectionModel model(testing::crossing_paths(), 0, c);
  core::Rng rng(3);
  // Both reach the centre of the crossing after the step.
  State s = crossing_state(100.0 - 5.0, 100.0 - 5.0);
  s.ego_v_mps = 10.0;
  s.others[0].v_mps = 10.0;
  const auto r = model.step(s, 2, rng);  // action 0 m/s²
  EXPECT_TRUE(r.terminal);
  EXPECT_TRUE(r.next_state.crashed);
  EXPECT_NEAR(r.reward, -10000.0, 1e-9);  // at v_des, no acceleration
}

TEST(Crash, MidpointCheckCatchesTunnelling) {
  // The other crosses the ego's lane within one step: at both sample times it is clear.
  const auto paths = testing::crossing_paths();
  ModelConfig c = quiet_config();
  c.others_desired_speed_mps = 16.0;
  c.crash_checks_per_step = 1;
  const IntersectionModel once(paths, 0, c);
  c.crash_checks_per_step = 2;
  const IntersectionModel twice(paths, 0, c);
  core::Rng rng(5);
  State s = crossing_state(100.0, 100.0 - 4.0);  // ego standing in the crossing
  s.others[0].v_mps = 16.0;                      // 8 m per step: from y = -4 to y = +4
  EXPECT_FALSE(once.crashed(s));
  EXPECT_FALSE(once.step(s, 2, rng).next_state.crashed);
  EXPECT_TRUE(twice.step(s, 2, rng).next_state.crashed);
}

TEST(Reward, StepComposesPiecesAndGoalIsTerminal) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet_config());
  core::Rng rng(4);
  State s;
  s.ego_p_m = 20.0;
  s.ego_v_mps = 6.0;
  const auto r = model.step(s, 3, rng);  // +1 m/s²: v' = 6.5, Δv = 3.5
  EXPECT_FALSE(r.terminal);
  EXPECT_NEAR(r.reward, -100.0 * 3.5 - 1.0, 1e-9);
  EXPECT_NEAR(model.ego_goal_m(), 200.0 - 2.5, 1e-9);
  s.ego_p_m = 194.0;
  s.ego_v_mps = 10.0;
  const auto g = model.step(s, 2, rng);
  EXPECT_TRUE(g.terminal);
  EXPECT_FALSE(g.next_state.crashed);
  EXPECT_TRUE(model.at_goal(g.next_state));
}

TEST(Heuristic, ThreeStepLookaheadHoldsSpeed) {
  const IntersectionModel model(testing::crossing_paths(), 0, quiet_config());
  core::Rng rng(6);
  State s;
  s.ego_p_m = 20.0;
  s.ego_v_mps = 7.0;  // Δv = 3 for three steps at a = 0
  EXPECT_NEAR(model.heuristic_value(s, rng), 3.0 * -300.0, 1e-9);
  // Heading into a standing vehicle in the crossing: the lookahead sees the crash.
  State c = crossing_state(90.0, 100.0);
  c.ego_v_mps = 10.0;
  EXPECT_NEAR(model.heuristic_value(c, rng), -10000.0, 1e-9);
}

}  // namespace
}  // namespace crossplan::model

namespace crossplan::model {
namespace {

// Straight 50 m, right arc (r = 10 m, 60°), straight 10 m, left arc (r = 10 m, 60°), straight 50 m.
road::PathSet s_bend() {
  auto line = testing::straight({0.0, 0.0}, {50.0, 0.0});
  testing::append_arc(line, 10.0, -std::acos(-1.0) / 3.0);
  testing::append_straight(line, 10.0);
  testing::append_arc(line, 10.0, std::acos(-1.0) / 3.0);
  testing::append_straight(line, 50.0);
  road::PathSet set = testing::crossing_paths();
  set.paths[0].centreline = geometry::Path(line);
  set.conflicts.clear();
  return set;
}

TEST(Reward, DesiredSpeedProfileIsFollowable) {
  const double arc = 10.0 * std::acos(-1.0) / 3.0;  // 10.47 m
  const double middle_straight = 50.0 + arc + 5.0;
  ModelConfig pointwise;
  pointwise.v_des_accel_mps2 = 0.0;
  const IntersectionModel raw(s_bend(), 0, pointwise);
  // Pointwise (paper): back to v_lim on the 10 m straight between the arcs.
  EXPECT_NEAR(raw.v_des(middle_straight), 10.0, 1e-6);
  EXPECT_NEAR(raw.v_des(50.0 + 0.5 * arc), std::sqrt(0.5 * 10.0), 0.05);
  const IntersectionModel smooth(s_bend(), 0, ModelConfig{});  // at most 1 m/s²
  const double curve = std::sqrt(0.5 * 10.0);
  EXPECT_NEAR(smooth.v_des(50.0 + 0.5 * arc), curve, 0.05);
  // The straight's peak: what 1 m/s² reaches from the arc's end (5 m, plus the 4 m window
  // that spreads the arc's curvature), far below v_lim.
  EXPECT_LT(smooth.v_des(middle_straight), std::sqrt(curve * curve + 2.0 * 1.0 * (5.0 + 4.0)));
  // Braking from v_lim = 10 to the curve speed at 1 m/s² takes (100 - 5) / 2 = 47.5 m.
  EXPECT_NEAR(smooth.v_des(1.0), 10.0, 1e-6);
  EXPECT_LT(smooth.v_des(10.0), 10.0);
  // Followable: v² changes by at most 2 a Δp between neighbouring points (2% for the table's
  // grid, which is not exactly 0.5 m).
  for (double p = 0.0; p + 0.5 < 180.0; p += 0.5) {
    const double a = smooth.v_des(p);
    const double b = smooth.v_des(p + 0.5);
    ASSERT_LE(std::abs(b * b - a * a), 1.02 * 2.0 * 1.0 * 0.5) << "p " << p;
  }
}

// Upstream of its path (a handover farther out than the path's run-in) the ego is on a road the
// path set does not have: its v_des there is v_lim ramped down at v_des_accel to the path's
// start, not the start's curve speed held all the way (Bologna's Pepoli_3_351 crawled 100 m at
// 2.5 m/s towards junction 47).
TEST(Reward, DesiredSpeedUpstreamOfThePathRampsToItsStart) {
  auto line = testing::straight({0.0, 0.0}, {1.0, 0.0});
  testing::append_arc(line, 10.0, -std::acos(-1.0) / 2.0);  // the path starts in a curve
  testing::append_straight(line, 50.0);
  road::PathSet set = testing::crossing_paths();
  set.paths[0].centreline = geometry::Path(line);
  set.conflicts.clear();
  const IntersectionModel smooth(set, 0, ModelConfig{});  // a_lat 0.5, ramp 1 m/s², v_lim 10
  const double start = smooth.v_des(0.0);
  ASSERT_LT(start, 3.0);
  EXPECT_NEAR(smooth.v_des(-10.0), std::sqrt(start * start + 2.0 * 1.0 * 10.0), 1e-9);
  EXPECT_NEAR(smooth.v_des(-200.0), 10.0, 1e-9);
  for (double p = -60.0; p < 0.0; p += 0.5) {  // followable into the path
    const double a = smooth.v_des(p);
    const double b = smooth.v_des(p + 0.5);
    ASSERT_LE(std::abs(b * b - a * a), 1.02 * 2.0 * 1.0 * 0.5) << "p " << p;
  }
  ModelConfig pointwise;  // no ramp (the paper's v_des): the start's value
  pointwise.v_des_accel_mps2 = 0.0;
  const IntersectionModel raw(set, 0, pointwise);
  EXPECT_DOUBLE_EQ(raw.v_des(-10.0), raw.v_des(0.0));
}

}  // namespace
}  // namespace crossplan::model
