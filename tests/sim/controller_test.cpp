#include "crossplan/sim/controller.hpp"

#include <gtest/gtest.h>

#include "crossplan/sim/area.hpp"
#include "sim/support/roundabout_fixture.hpp"

namespace crossplan::sim {
namespace {

using Fixture = testing::RoundaboutFixture;

PlannerConfig small_planner(const std::string& kind = "abt") {
  PlannerConfig planner;
  planner.episodes = 200;
  planner.particles = 50;
  planner.kind = kind;
  return planner;
}

// With every driver at the limits' speed (others_speed_factor_sd = 0): across a change of the
// tracked set the tree is advanced only to children whose kept vehicles' cells are exactly the
// measured ones, and with drivers' speed factors (the default 0.1) the kept car's predicted cells
// spread so that this exact cell is often missing and the tree starts empty (a known limit:
// tree_resets 15-25 % higher than with the nearest-child match of advance(); README § POMDP
// solver, "Tree reuse").
TEST(Controller, ReusesTheTreeWhileTheVehiclesStayTheSame) {
  model::ModelConfig config;
  config.others_speed_factor_sd = 0.0;
  const Fixture f = Fixture::make(config);
  PlannerConfig planner = small_planner();
  planner.episodes = 400;  // enough that the measured cell is among the applied action's children
  Controller controller(f.model, planner, 1, 2);
  const size_t k = f.other_path();
  const Decision first = controller.decide(10.0, 8.0, {f.on_path("a", k, 20.0, 6.0)});
  EXPECT_TRUE(first.tree_reset);
  EXPECT_FALSE(first.tree_empty_start);
  EXPECT_EQ(first.episodes, 400);
  ASSERT_GE(first.action, 0);
  EXPECT_DOUBLE_EQ(first.accel_mps2, f.model.action_accel_mps2(first.action));
  const Decision second = controller.decide(14.0, 8.0, {f.on_path("a", k, 23.0, 6.0)});
  EXPECT_FALSE(second.tree_reset);  // tree_reuse_test.cpp: an empty start is a reset too
  const Decision third =
      controller.decide(18.0, 8.0, {f.on_path("a", k, 26.0, 6.0), f.on_path("b", k, 5.0, 6.0)});
  EXPECT_FALSE(third.tree_reset);  // planner.reuse = revise (tests/sim/tree_reuse_test.cpp)
  EXPECT_EQ(controller.belief().tracked_ids().size(), 2u);
  EXPECT_EQ(controller.decisions(), 3);
}

// Across a change of the tracked set the tree is advanced to the child nearest the kept vehicles'
// cells, as without a change (planner.match_cells): with drivers' speed factors the kept car's
// predicted cells spread and its exact cell was often missing, so the tree started empty.
TEST(Controller, ReusesTheTreeAcrossANewVehicleWhenTheKeptOnesCellsSpread) {
  for (const double sd : {0.0, 0.1, 0.2}) {
    model::ModelConfig config;
    config.others_speed_factor_sd = sd;
    const Fixture f = Fixture::make(config);
    PlannerConfig planner = small_planner();
    planner.episodes = 400;
    Controller controller(f.model, planner, 1, 2);
    const size_t k = f.other_path();
    controller.decide(10.0, 8.0, {f.on_path("a", k, 20.0, 6.0)});
    controller.decide(14.0, 8.0, {f.on_path("a", k, 23.0, 6.0)});
    const Decision third =
        controller.decide(18.0, 8.0, {f.on_path("a", k, 26.0, 6.0), f.on_path("b", k, 5.0, 6.0)});
    EXPECT_FALSE(third.tree_reset) << "speed factor sd " << sd;
    EXPECT_FALSE(third.tree_empty_start) << "speed factor sd " << sd;
  }
}

// plan_cpu_ms is the decision's own CPU time: positive, and never more than its wall time (one
// thread), however loaded the machine is.
TEST(Controller, TimesEachDecisionInWallAndThreadCpuTime) {
  const Fixture f = Fixture::make();
  Controller controller(f.model, small_planner(), 1, 2);
  const size_t k = f.other_path();
  for (int step = 0; step < 3; ++step) {
    const Decision d =
        controller.decide(10.0 + 4.0 * step, 8.0, {f.on_path("a", k, 20.0 + 3.0 * step, 6.0)});
    EXPECT_GT(d.plan_cpu_ms, 0.0);
    EXPECT_LE(d.plan_cpu_ms, d.plan_ms + 1e-3);
  }
}

TEST(Controller, IsDeterministicForFixedSeeds) {
  const Fixture f = Fixture::make();
  const size_t k = f.other_path();
  std::vector<double> runs[2];
  for (auto& accelerations : runs) {
    Controller controller(f.model, small_planner(), 5, 6);
    for (int step = 0; step < 4; ++step) {
      accelerations.push_back(
          controller.decide(10.0 + 4.0 * step, 8.0, {f.on_path("a", k, 20.0 + 3.0 * step, 6.0)})
              .accel_mps2);
    }
  }
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(Controller, ConstantBaselineHoldsItsSpeedAndStillTracks) {
  const Fixture f = Fixture::make();
  Controller controller(f.model, small_planner("constant"), 1, 2);
  const size_t k = f.other_path();
  for (int step = 0; step < 3; ++step) {
    const Decision d =
        controller.decide(10.0 + 4.0 * step, 8.0, {f.on_path("a", k, 20.0 + 3.0 * step, 6.0)});
    EXPECT_EQ(d.accel_mps2, 0.0);
    EXPECT_EQ(d.episodes, 0);
    ASSERT_GE(d.action, 0);
    EXPECT_EQ(f.model.action_accel_mps2(d.action), 0.0);
  }
  EXPECT_EQ(controller.belief().tracked_ids().size(), 1u);
}

// planner.shield = 1: a car standing 5 m (bumpers) ahead of the ego doing 8 m/s on its path is
// too close to stop behind at the action set's -2 m/s²; the shield brakes at the ego's vType
// decel (set_ego_decel_mps2) and says so. Without the shield the planner's action stands.
TEST(Controller, TheShieldBrakesAtTheEgosDecelForACarTooCloseAhead) {
  const Fixture f = Fixture::make();
  const auto ego = static_cast<std::size_t>(f.area.ego_path);
  const std::vector<model::VehicleMeasurement> z = {f.on_path("a", ego, 30.0, 0.0)};
  PlannerConfig shielded = small_planner();
  shielded.shield = 1;
  Controller with(f.model, shielded, 1, 2);
  with.set_ego_decel_mps2(6.0);
  const Decision d = with.decide(20.0, 8.0, z);
  EXPECT_EQ(d.shield, model::ShieldRule::kLeader);
  EXPECT_DOUBLE_EQ(d.accel_mps2, -6.0);
  EXPECT_EQ(d.action, -1);
  Controller without(f.model, small_planner(), 1, 2);
  const Decision pure = without.decide(20.0, 8.0, z);
  EXPECT_EQ(pure.shield, model::ShieldRule::kNone);
  EXPECT_GE(pure.accel_mps2, -2.0);
}

}  // namespace
}  // namespace crossplan::sim
