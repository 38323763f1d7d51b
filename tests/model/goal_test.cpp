// The goal: one definition (IntersectionModel::at_goal) for the model and the closed loop, at the
// area's exit by default (model.goal_at_area_exit), and the Δt = 1 s roundabout deadlock it ends.
#include <gtest/gtest.h>

#include <filesystem>

#include "crossplan/model/intersection_model.hpp"
#include "crossplan/pomdp/abt_solver.hpp"
#include "crossplan/road/build.hpp"
#include "crossplan/road/net.hpp"
#include "model/support/synthetic_paths.hpp"

namespace crossplan::model {
namespace {

road::PathSet roundabout_paths() {
  const auto net = road::read_net(std::filesystem::path(CROSSPLAN_SOURCE_DIR) /
                                  "sumo_scenarios/roundabout/roundabout.net.xml");
  return road::build_path_set(net, {"rE", "rN", "rW", "rS"});
}

TEST(Goal, AtTheAreaExitOrThePathEndWhicheverComesFirst) {
  road::PathSet paths = testing::crossing_paths();  // 200 m, area exit at the end
  paths.paths[0].area_exit_m = 150.0;
  const IntersectionModel exit_goal(paths, 0, ModelConfig{});
  EXPECT_NEAR(exit_goal.ego_goal_m(), 152.5, 1e-9);  // the rear bumper past the exit
  EXPECT_FALSE(exit_goal.at_goal(152.4));
  EXPECT_TRUE(exit_goal.at_goal(152.5));
  paths.paths[0].area_exit_m = 199.0;  // a run-out shorter than the ego
  EXPECT_NEAR(IntersectionModel(paths, 0, ModelConfig{}).ego_goal_m(), 197.5, 1e-9);
  ModelConfig paper;
  paper.goal_at_area_exit = 0;
  paths.paths[0].area_exit_m = 150.0;
  EXPECT_NEAR(IntersectionModel(paths, 0, paper).ego_goal_m(), 197.5, 1e-9);
}

// The deadlock of issue 8: at Δt = 1 s the ego stood on the ring just before its exit (v_des
// ≈ 1.8 m/s there, nobody around) and held 0 m/s². With the goal at the end of the path, 30 m of
// exit lane away, no episode of the tree (horizon 5 + 3 lookahead steps, c = 20000 so nearly
// uniform continuations) reached it, and a faster ego only risked over-speeding on the curve.
TEST(Goal, StandingEgoBeforeItsRoundaboutExitDrivesOnAtOneSecondSteps) {
  const road::PathSet paths = roundabout_paths();
  const int ego = paths.index_of("S_in_0>N_out_0");
  ASSERT_GE(ego, 0);
  ModelConfig config;
  config.dt_s = 1.0;
  const IntersectionModel model(paths, ego, config);
  State s;
  s.ego_p_m = paths.paths[static_cast<std::size_t>(ego)].area_exit_m - 2.8;  // (2.7, 24.1)
  s.ego_v_mps = 0.0;
  ASSERT_LT(model.v_des(s.ego_p_m), 2.0);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    pomdp::SolverConfig solver_config;
    solver_config.seed = seed;
    pomdp::AbtSolver<IntersectionModel> solver(model, solver_config);
    solver.reset({s});
    EXPECT_GT(model.action_accel_mps2(solver.plan().action), 0.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace crossplan::model
