// Leader safety (issue 8 / issue 9 "Queues and lanes near the area"; intersection_model.hpp
// § Leader safety): the ego never takes an action after which it could not stop behind the
// vehicle ahead of it on its lanes, whatever the model predicts that vehicle to do.
#include <gtest/gtest.h>

#include <cmath>

#include "crossplan/model/belief.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "model/support/noise_free_config.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

// The ego on path 0 of the crossing at ego_p_m doing ego_v_mps; one vehicle on `path` at p_m.
State with_one(double ego_p_m, double ego_v_mps, int path, double p_m, double v_mps) {
  State s;
  s.ego_p_m = ego_p_m;
  s.ego_v_mps = ego_v_mps;
  s.num_others = 1;
  s.others[0].path = path;
  s.others[0].p_m = p_m;
  s.others[0].v_mps = v_mps;
  return s;
}

TEST(LeaderSafety, ConditionMatchesTheClosedForm) {
  const IntersectionModel model(testing::crossing_paths(), 0, testing::noise_free_config());
  // Ego at 8 m/s holding its speed for 0.5 s (4 m), then braking at 2 m/s² (16 m), keeping
  // leader_min_gap_m (2 m): a standing leader needs a gap of 22 m.
  EXPECT_TRUE(model.can_stop_behind(22.01, 0.0, 8.0, 0.0));
  EXPECT_FALSE(model.can_stop_behind(21.99, 0.0, 8.0, 0.0));
  // At +1 m/s²: 4.125 m travelled, 8.5² / 4 = 18.0625 m to stop: 24.1875 m.
  EXPECT_TRUE(model.can_stop_behind(24.2, 0.0, 8.0, 1.0));
  EXPECT_FALSE(model.can_stop_behind(24.17, 0.0, 8.0, 1.0));
  // A leader at 8 m/s braking at 4.5 m/s² travels 3.4375 m in the step and 3.674 more (5.75² / 9)
  // until it stands: the ego holding 8 m/s needs 22 - 7.111 = 14.889 m.
  EXPECT_TRUE(model.can_stop_behind(14.9, 8.0, 8.0, 0.0));
  EXPECT_FALSE(model.can_stop_behind(14.87, 8.0, 8.0, 0.0));
}

TEST(LeaderSafety, OnlyBrakingIsLegalCloseBehindAStandingLeader) {
  const auto paths = testing::crossing_paths();
  const IntersectionModel model(paths, 0, testing::noise_free_config());
  // Bumper gap 18 m (centres 23 m apart).
  const State close = with_one(50.0, 8.0, 0, 73.0, 0.0);
  ASSERT_EQ(model.ego_leader(close).vehicle, 0);
  EXPECT_NEAR(model.ego_leader(close).gap_m, 18.0, 1e-9);
  for (int a = 0; a < model.num_actions(); ++a) {
    EXPECT_EQ(model.is_legal(close, a), model.action_accel_mps2(a) == -2.0) << "action " << a;
  }
  // 40 m gap: every action is legal.
  const State far = with_one(50.0, 8.0, 0, 95.0, 0.0);
  for (int a = 0; a < model.num_actions(); ++a) {
    EXPECT_TRUE(model.is_legal(far, a)) << "action " << a;
  }
  // A vehicle in the crossing zone ahead is not a leader (the ego yields to it or not: the
  // tree's choice, with the crash cost), nor is one behind the ego.
  EXPECT_EQ(model.ego_leader(with_one(90.0, 8.0, 1, 100.0, 0.0)).vehicle, IntersectionModel::kNone);
  EXPECT_EQ(model.ego_leader(with_one(90.0, 8.0, 0, 80.0, 0.0)).vehicle, IntersectionModel::kNone);
  // The paper's action set: everything legal.
  ModelConfig paper = testing::noise_free_config();
  paper.leader_safety = 0;
  const IntersectionModel unsafe(paths, 0, paper);
  for (int a = 0; a < unsafe.num_actions(); ++a) {
    EXPECT_TRUE(unsafe.is_legal(close, a));
  }
}

TEST(LeaderSafety, LeaderOnASharedLaneCounts) {
  // Fork: the ego on "S>N" (path 0), the other on "S>E" (path 1) on the shared entry, 15 m ahead.
  const IntersectionModel model(testing::fork_paths(), 0, testing::noise_free_config());
  State s = with_one(40.0, 8.0, 1, 60.0, 0.0);
  const auto lead = model.ego_leader(s);
  ASSERT_EQ(lead.vehicle, 0);
  EXPECT_NEAR(lead.gap_m, 15.0, 1e-9);
  EXPECT_FALSE(model.is_legal(s, 2));  // holding 8 m/s
}

// Closed loop in the model: a leader stands at the crossing zone of the ego's path for as long
// as the run lasts (it yields to something the ego does not see; the model predicts it to drive
// off, its road being free). The ego, 45 m behind it at 8 m/s, plans every step (22.5 s) from the
// belief of the measured leader. It must stop behind it. With the paper's action set it ran into
// it (the tree, expecting the leader to go, kept its speed too long for its 2 m/s² braking).
double min_gap_behind_standing_leader(int leader_safety, std::uint64_t seed) {
  const auto paths = testing::crossing_paths();
  ModelConfig config;
  config.leader_safety = leader_safety;
  const IntersectionModel model(paths, 0, config);
  pomdp::SolverConfig solver_config;
  solver_config.seed = seed;
  solver_config.episodes_per_step = 500;
  Belief belief(model, solver_config.particles);
  core::Rng rng(seed * 17 + 3);
  const double leader_p = 97.0 - 2.5;  // its front at the zone start (98.4 m) less 1.4 m
  const auto& line = paths.paths[0].centreline;
  VehicleMeasurement z;
  z.id = "leader";
  z.position_m = line.position(leader_p);
  z.heading = line.heading(leader_p);
  z.velocity_mps = core::Vec2(0.0, 0.0);
  double p = leader_p - 5.0 - 45.0;
  double v = 8.0;
  double applied = 0.0;
  double min_gap = 1e9;
  for (int k = 0; k < 45; ++k) {
    belief.update(p, v, applied, {z}, rng);
    pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
    solver.reset(belief.particles());
    applied = model.action_accel_mps2(solver.plan().action);
    const double v1 = v + applied * config.dt_s;
    p += v1 >= 0.0 ? v * config.dt_s + 0.5 * applied * config.dt_s * config.dt_s
                   : v * v / (-2.0 * applied);
    v = std::max(0.0, v1);
    min_gap = std::min(min_gap, leader_p - p - 5.0);
  }
  return min_gap;
}

TEST(LeaderSafety, StopsBehindALeaderThatDoesNotDriveOff) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    // leader_min_gap_m (2 m) less what the belief's estimate of a standing car may be off by.
    EXPECT_GE(min_gap_behind_standing_leader(1, seed), 0.5) << "seed " << seed;
  }
}

TEST(LeaderSafety, PapersActionSetRunsIntoIt) {
  // The reproduction of the failure (roundabout5 entry, Bologna queues): not a requirement, a
  // record that the rule is what makes the difference.
  int hits = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    hits += min_gap_behind_standing_leader(0, seed) < 0.0 ? 1 : 0;
  }
  EXPECT_GT(hits, 0);
}

}  // namespace
}  // namespace crossplan::model
