// The safety shield in closed loop (planner.shield, model/shield.hpp) on a generated roundabout
// where the unshielded planner crashes: roundabout4 net 4 seed 3 of the generated-junction sweep
// (main 7dcb655, planner.shield=0: the ego drives at about 7.5 m/s up to its ring entry and
// brakes at -2 m/s² too late, a crash). With the shield's yield rule it stops before the entry
// and then reaches the goal.
#include <gtest/gtest.h>

#include "crossplan/core/text.hpp"
#include "crossplan/sim/scenario.hpp"
#include "sim/support/generated_junctions.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

TEST(ShieldClosedLoop, AvoidsTheRingEntryCrashOfAGeneratedRoundabout) {
  const auto scenario = fresh_dir("shield_roundabout4_net4");
  generate_junction({"roundabout", 4}, 4, scenario);
  const auto out = scenario / "run";
  const ProcessResult run = run_crossplan(
      {"run", scenario.string(), "--seed", "3", "--out", out.string(), "--quiet", "--set",
       "model.a_lat_max_mps2=" + core::format_double(kSumoTurnLateralAccelMps2), "--set",
       "planner.shield=1"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const nlohmann::json s = read_json(out / "summary.json");
  EXPECT_FALSE(s["crashed"].get<bool>()) << s.dump();
  EXPECT_EQ(s["sumo_collisions"].get<int>(), 0) << s.dump();
  EXPECT_EQ(s["outcome"], "goal") << s.dump();
  EXPECT_GE(s["shield_interventions"].get<int>(), 1) << s.dump();
}

}  // namespace
}  // namespace crossplan::sim::testing
