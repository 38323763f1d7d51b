// The baselines of planner.kind with SUMO (policy.hpp; README § Baselines).
//   sumo: SUMO's own driver drives the ego; crossplan only measures. Oracle: SUMO itself — the
//         ego's speed in trajectory.csv at every planning step equals the ego's speed in the FCD
//         output of the `sumo` binary running the same scenario with crossplan's SUMO options
//         and seed, and in replay traffic its time to goal equals the recording's
//         sumo_time_to_goal_s (the unmodified run).
//   gap:  rule-based gap acceptance reaches the goal on the bundled scenarios without a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include <pugixml.hpp>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

struct BaselineRun {
  ProcessResult process;
  nlohmann::json summary;
  std::filesystem::path dir;
};

BaselineRun run_kind(const std::string& scenario, int seed, const std::string& kind,
                     std::vector<std::string> extra = {}) {
  BaselineRun run;
  const std::filesystem::path base = fresh_dir("baseline_" + kind + "_" + scenario);
  run.dir = base / ("seed" + std::to_string(seed));
  std::vector<std::string> args = {"run",
                                   scenario_dir(scenario).string(),
                                   "--seed",
                                   std::to_string(seed),
                                   "--out",
                                   run.dir.string(),
                                   "--quiet",
                                   "--set",
                                   "planner.kind=" + kind};
  args.insert(args.end(), extra.begin(), extra.end());
  run.process = run_crossplan(args);
  if (run.process.exit_status == 0) {
    run.summary = read_json(run.dir / "summary.json");
  }
  return run;
}

// The ego's speed per simulation time (0.1 s steps, keyed in tenths) in SUMO's FCD output of the
// unmodified scenario, run by the `sumo` binary with crossplan's options (src/sumo/api_world.hpp).
std::map<long, double> sumo_ego_speeds(const std::string& scenario, int seed, double end_s,
                                       const std::filesystem::path& dir) {
  const std::filesystem::path fcd = dir / "fcd.xml";
  const std::string sumocfg = (scenario_dir(scenario) / (scenario + ".sumocfg")).string();
  const std::string command =
      "SUMO_HOME=/usr/share/sumo sumo -c " + shell_quoted(sumocfg) + " --seed " +
      std::to_string(seed) +
      " --step-length 0.1 --collision.check-junctions true --collision.mingap-factor 0"
      " --collision.action warn --time-to-teleport -1 --step-method.ballistic true"
      " --no-step-log true --no-warnings true --precision 6 --end " +
      std::to_string(end_s) + " --fcd-output " + shell_quoted(fcd.string()) + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(fcd.c_str())) << fcd;
  std::map<long, double> speeds;
  for (const auto& step : doc.child("fcd-export").children("timestep")) {
    const auto ego = step.find_child_by_attribute("vehicle", "id", "ego");
    if (ego) {
      speeds[std::lround(step.attribute("time").as_double() * 10.0)] =
          ego.attribute("speed").as_double();
    }
  }
  return speeds;
}

TEST(SumoBaseline, EgoDrivesExactlyAsInTheUnmodifiedSumoRun) {
  const int seed = 1;
  const BaselineRun run = run_kind("roundabout", seed, "sumo");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  const auto& s = run.summary;
  ASSERT_EQ(s["outcome"], "goal") << s.dump();
  EXPECT_FALSE(s["crashed"].get<bool>());
  // The same outputs as every kind.
  for (const char* file : {"summary.json", "trajectory.csv", "status.json", "config.ini"}) {
    EXPECT_TRUE(std::filesystem::exists(run.dir / file)) << file;
  }
  EXPECT_EQ(read_json(run.dir / "status.json")["status"], "done");
  EXPECT_NE(read_text(run.dir / "config.ini").find("kind = sumo"), std::string::npos);

  const double goal_s = s["handover_time_s"].get<double>() + s["time_to_goal_s"].get<double>();
  const auto sumo_speeds = sumo_ego_speeds("roundabout", seed, goal_s + 1.0, run.dir.parent_path());
  int compared = 0;
  double slowest = 1e9;
  for (const auto& row : read_csv(run.dir / "trajectory.csv")) {
    if (row.at("role") != "ego") {
      continue;
    }
    // SUMO labels a step's outputs with the time at the step's start; World::time_s() (libsumo's
    // clock) reads its end: the state at time_s is the FCD's at time_s - 0.1.
    const long tenth = std::lround(std::stod(row.at("time_s")) * 10.0) - 1;
    ASSERT_TRUE(sumo_speeds.count(tenth)) << row.at("time_s");
    const double v = std::stod(row.at("speed_mps"));
    EXPECT_NEAR(v, sumo_speeds.at(tenth), 1e-5) << "t = " << row.at("time_s");
    slowest = std::min(slowest, v);
    ++compared;
  }
  EXPECT_GT(compared, 10);
  // SUMO's driver yields to the ring vehicles (README § Scenarios): the speeds compared vary.
  EXPECT_LT(slowest, 5.0);
}

TEST(SumoBaseline, TimeToGoalInReplayIsTheRecordedSumoDriversTime) {
  for (const int seed : {1, 2}) {
    const BaselineRun run = run_kind("threeway", seed, "sumo", {"--traffic", "replay"});
    ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
    const auto& s = run.summary;
    ASSERT_EQ(s["outcome"], "goal") << s.dump();
    ASSERT_FALSE(s["sumo_time_to_goal_s"].is_null()) << s.dump();
    EXPECT_NEAR(s["time_to_goal_s"].get<double>(), s["sumo_time_to_goal_s"].get<double>(), 1e-9)
        << "seed " << seed;
    EXPECT_EQ(s["foe_emergency_brakes"].get<int>(), 0);
  }
}

class GapBaseline : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(GapBaseline, ReachesTheGoalWithoutACrash) {
  const auto& [scenario, seed] = GetParam();
  const BaselineRun run = run_kind(scenario, seed, "gap");
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << run.summary.dump();
  EXPECT_FALSE(run.summary["crashed"].get<bool>()) << run.summary.dump();
  EXPECT_EQ(run.summary["sumo_collisions"].get<int>(), 0) << run.summary.dump();
  EXPECT_EQ(run.summary["planning_steps"].get<int>() > 0, true);
}

INSTANTIATE_TEST_SUITE_P(Bundled, GapBaseline,
                         ::testing::Combine(::testing::Values("roundabout", "threeway"),
                                            ::testing::Values(1, 2)));

}  // namespace
}  // namespace crossplan::sim::testing
