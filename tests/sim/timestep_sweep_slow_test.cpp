// Every bundled scenario (sumo_scenarios/*) at planning periods Δt = 1, 0.5 and 0.25 s reaches
// the goal without a crash (ours or SUMO's) — issue 8, "Deadlock at Δt = 1 s" — and without making
// another driver brake harder than its vType decel (foe_emergency_brakes; roundabout_random at
// Δt = 0.25 s seed 2 had a ring car brake at 9 m/s² for the ego creeping onto its entry until the
// model's others followed an ego on the junction, ModelConfig::others_follow_ego_on_junction). Δt =
// 0.25 s runs SUMO at 0.05 s (run.sumo_step_s). Seeds 1..kSeeds; CROSSPLAN_TIMESTEP_SEEDS=N for
// more.
#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <sstream>
#include <tuple>

#include "sim/support/generated_junctions.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

constexpr int kSeeds = 2;

// Cases that fail on main and are therefore run and reported but not enforced (issue 8). Such a
// case prints "NOT ENFORCED YET" and is reported as skipped when it fails; remove it from here as
// soon as it passes. None now: roundabout_random at Δt = 0.25 s, where the ego stood at the ring
// entry, reaches the goal in both seeds since the ring-standoff fix (2fb2495, 22 Dec).
const std::set<std::tuple<std::string, double>>& not_yet_enforced() {
  static const std::set<std::tuple<std::string, double>> none;
  return none;
}

using Case = std::tuple<std::string, double>;

class TimestepSweep : public ::testing::TestWithParam<Case> {};

TEST_P(TimestepSweep, ReachesTheGoalSafely) {
  const auto& [scenario, dt_s] = GetParam();
  const int seeds = env_count("CROSSPLAN_TIMESTEP_SEEDS", kSeeds);
  std::ostringstream failures;
  int failed = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::ostringstream name;
    name << scenario << "_dt" << dt_s << "_" << seed;
    const auto dir = fresh_dir(name.str());
    std::ostringstream dt_text;
    dt_text << "planner.dt_s=" << dt_s;
    std::vector<std::string> args = {"run",        scenario_dir(scenario).string(),
                                     "--seed",     std::to_string(seed),
                                     "--out",      dir.string(),
                                     "--quiet",    "--set",
                                     dt_text.str()};
    if (dt_s < 0.5) {
      args.insert(args.end(), {"--set", "run.sumo_step_s=0.05"});
    }
    const ProcessResult process = run_crossplan(args);
    ASSERT_EQ(process.exit_status, 0) << process.err;
    const auto s = read_json(dir / "summary.json");
    std::cout << scenario << " dt " << dt_s << " seed " << seed << ": " << s.dump() << "\n";
    const bool ok = s["outcome"] == "goal" && !s["crashed"].get<bool>() &&
                    s["sumo_collisions"].get<int>() == 0 &&
                    s["foe_emergency_brakes"].get<int>() == 0;
    if (!ok) {
      ++failed;
      failures << "  tools/crossplan run sumo_scenarios/" << scenario << " --seed " << seed
               << " --set " << dt_text.str() << (dt_s < 0.5 ? " --set run.sumo_step_s=0.05" : "")
               << "  -> " << s.dump() << "\n";
    }
    std::filesystem::remove_all(dir);
  }
  if (failed > 0 && not_yet_enforced().count(GetParam()) > 0) {
    GTEST_SKIP() << "NOT ENFORCED YET (issue 8, ego standing at the ring): " << failed << " of "
                 << seeds << " seeds fail:\n"
                 << failures.str();
  }
  EXPECT_EQ(failed, 0) << failures.str();
}

INSTANTIATE_TEST_SUITE_P(
    BundledScenarios, TimestepSweep,
    ::testing::Combine(::testing::Values("roundabout", "threeway", "fourway", "roundabout_random"),
                       ::testing::Values(1.0, 0.5, 0.25)),
    [](const ::testing::TestParamInfo<Case>& info) {
      const double dt = std::get<1>(info.param);
      const std::string dt_name = dt == 1.0 ? "1s" : dt == 0.5 ? "0p5s" : "0p25s";
      return std::get<0>(info.param) + "_dt" + dt_name;
    });

}  // namespace
}  // namespace crossplan::sim::testing
