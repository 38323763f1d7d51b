// Closed loops with SUMO through the crossplan binary (one SUMO per process). Issue 5 § Tests.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim::testing {
namespace {

struct RunResult {
  ProcessResult process;
  nlohmann::json summary;
  std::filesystem::path dir;
};

RunResult run_scenario(const std::string& scenario, int seed, std::vector<std::string> extra = {}) {
  RunResult run;
  run.dir = fresh_dir(scenario + "_" + std::to_string(seed));
  std::vector<std::string> args = {"run",    scenario_dir(scenario).string(),
                                   "--seed", std::to_string(seed),
                                   "--out",  run.dir.string(),
                                   "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  run.process = run_crossplan(args);
  if (run.process.exit_status == 0) {
    run.summary = read_json(run.dir / "summary.json");
  }
  return run;
}

std::string describe(const RunResult& run) {
  return run.process.err + (run.summary.is_null() ? "" : run.summary.dump());
}

// Yielding, read off the trajectories: the time the ego enters the ring (its centre comes within
// `ring_radius_m` + 1.5 m of `centre`), where, and the time each other vehicle passes closest to
// that entry point (only vehicles that come within 3 m of it).
struct RingEntry {
  double ego_time_s = -1.0;
  std::map<std::string, double> foe_pass_time_s;
};

RingEntry ring_entry(const std::filesystem::path& trajectory, double centre_x, double centre_y,
                     double ring_radius_m) {
  const auto rows = read_csv(trajectory);
  RingEntry entry;
  double ex = 0.0;
  double ey = 0.0;
  for (const auto& r : rows) {
    const double x = std::stod(r.at("x_m"));
    const double y = std::stod(r.at("y_m"));
    if (r.at("role") == "ego" && std::hypot(x - centre_x, y - centre_y) < ring_radius_m + 1.5) {
      entry.ego_time_s = std::stod(r.at("time_s"));
      ex = x;
      ey = y;
      break;
    }
  }
  std::map<std::string, double> closest_m;
  for (const auto& r : rows) {
    if (r.at("role") == "ego" || entry.ego_time_s < 0.0) {
      continue;
    }
    const double d = std::hypot(std::stod(r.at("x_m")) - ex, std::stod(r.at("y_m")) - ey);
    const std::string& id = r.at("id");
    if (d < 3.0 && (!closest_m.count(id) || d < closest_m[id])) {
      closest_m[id] = d;
      entry.foe_pass_time_s[id] = std::stod(r.at("time_s"));
    }
  }
  return entry;
}

class RoundaboutSeed : public ::testing::TestWithParam<int> {};

// Defaults: no crash (ours or SUMO's), no foe hard brake, goal reached, and the ego yielded to
// the ring vehicles: it slowed well below its 8 m/s approach speed.
TEST_P(RoundaboutSeed, YieldsSafelyAndReachesTheGoal) {
  const RunResult run = run_scenario("roundabout", GetParam());
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  const auto& s = run.summary;
  EXPECT_FALSE(s["crashed"].get<bool>()) << describe(run);
  EXPECT_EQ(s["sumo_collisions"].get<int>(), 0) << describe(run);
  EXPECT_EQ(s["foe_hard_brakes"].get<int>(), 0) << describe(run);
  EXPECT_EQ(s["outcome"], "goal") << describe(run);
  EXPECT_TRUE(s["reached_goal"].get<bool>()) << describe(run);
  EXPECT_LT(s["min_ego_speed_mps"].get<double>(), 5.0) << describe(run);
  // It did not cut them off: a clear gap to every vehicle throughout.
  EXPECT_GT(s["min_gap_m"].get<double>(), 2.0) << describe(run);
  // It let both ring vehicles pass its entry before entering (sumo_scenarios/roundabout: ring of
  // radius 20 m around (0, 0)); a constant-speed ego arrives between them.
  const RingEntry entry = ring_entry(run.dir / "trajectory.csv", 0.0, 0.0, 20.0);
  ASSERT_GT(entry.ego_time_s, 0.0) << "the ego never entered the ring";
  EXPECT_EQ(entry.foe_pass_time_s.size(), 2u) << "ring vehicles passing the ego's entry";
  for (const auto& [id, time_s] : entry.foe_pass_time_s) {
    EXPECT_LT(time_s, entry.ego_time_s) << id << " passed the entry after the ego entered";
  }
  std::filesystem::remove_all(run.dir);
}

INSTANTIATE_TEST_SUITE_P(ClosedLoop, RoundaboutSeed, ::testing::Range(1, 11));

class ThreewaySeed : public ::testing::TestWithParam<int> {};

TEST_P(ThreewaySeed, ReachesTheGoal) {
  const RunResult run = run_scenario("threeway", GetParam());
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_EQ(run.summary["outcome"], "goal") << describe(run);
  EXPECT_FALSE(run.summary["crashed"].get<bool>()) << describe(run);
  std::filesystem::remove_all(run.dir);
}

INSTANTIATE_TEST_SUITE_P(ClosedLoop, ThreewaySeed, ::testing::Range(1, 6));

class FourwaySeed : public ::testing::TestWithParam<int> {};

TEST_P(FourwaySeed, DoesNotCrash) {
  if (!std::filesystem::exists(scenario_dir("fourway") / "scenario.ini")) {
    GTEST_SKIP() << "sumo_scenarios/fourway is not there";
  }
  const RunResult run = run_scenario("fourway", GetParam());
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  EXPECT_FALSE(run.summary["crashed"].get<bool>()) << describe(run);
  EXPECT_EQ(run.summary["sumo_collisions"].get<int>(), 0) << describe(run);
  EXPECT_NE(run.summary["outcome"], "ego_lost") << describe(run);
  std::filesystem::remove_all(run.dir);
}

INSTANTIATE_TEST_SUITE_P(ClosedLoop, FourwaySeed, ::testing::Range(1, 6));

// The detectors can fail: an ego that holds its speed cuts the ring vehicles off.
TEST(ConstantBaseline, CrashesOrForcesHardBrakesInMostSeeds) {
  int failures = 0;
  int crashes_both = 0;
  const int seeds = 10;
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult run = run_scenario("roundabout", seed, {"--set", "planner.kind=constant"});
    ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
    const auto& s = run.summary;
    EXPECT_DOUBLE_EQ(s["min_ego_speed_mps"].get<double>(), 8.0) << describe(run);
    const bool ours = s["crashed"].get<bool>();
    const bool sumo = s["sumo_collisions"].get<int>() > 0;
    crashes_both += ours && sumo;
    failures += ours || sumo || s["foe_hard_brakes"].get<int>() > 0;
    std::filesystem::remove_all(run.dir);
  }
  EXPECT_GT(failures, seeds / 2);
  RecordProperty("failures", failures);
  RecordProperty("crashes_seen_by_both", crashes_both);
}

// The remote port (a sumo process over TraCI, as used for sumo-gui) drives the same closed loop:
// same seed, same decisions, so the same outcome at the same time as embedded libsumo.
TEST(ClosedLoopWorlds, LibtraciRunMatchesLibsumo) {
  const RunResult embedded = run_scenario("threeway", 2);
  const RunResult remote = run_scenario("threeway", 2, {"--world", "libtraci"});
  ASSERT_EQ(embedded.process.exit_status, 0) << embedded.process.err;
  ASSERT_EQ(remote.process.exit_status, 0) << remote.process.err;
  EXPECT_EQ(remote.summary["outcome"], embedded.summary["outcome"]) << describe(remote);
  EXPECT_EQ(remote.summary["time_to_goal_s"], embedded.summary["time_to_goal_s"])
      << describe(remote);
  EXPECT_EQ(remote.summary["planning_steps"], embedded.summary["planning_steps"])
      << describe(remote);
  EXPECT_DOUBLE_EQ(remote.summary["normalized_reward"].get<double>(),
                   embedded.summary["normalized_reward"].get<double>())
      << describe(remote);
}

// Outputs: the summary's keys, and its figures recomputed from trajectory.csv.
TEST(Outputs, SummaryIsConsistentWithTheTrajectory) {
  const RunResult run = run_scenario("threeway", 3);
  ASSERT_EQ(run.process.exit_status, 0) << run.process.err;
  const auto& s = run.summary;
  const std::vector<std::string>& keys = issue_summary_keys();
  EXPECT_EQ(s.size(), keys.size());
  for (const auto& key : keys) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["scenario"], "threeway");
  EXPECT_EQ(s["seed"], 3);
  const auto rows = read_csv(run.dir / "trajectory.csv");
  double reward_sum = 0.0;
  int decisions = 0;
  double min_speed = 1e9;
  double last_time = -1.0;
  double max_plan_ms = 0.0;
  for (const auto& row : rows) {
    if (row.at("role") != "ego") {
      continue;
    }
    min_speed = std::min(min_speed, std::stod(row.at("speed_mps")));
    const double t = std::stod(row.at("time_s"));
    EXPECT_GT(t, last_time);
    last_time = t;
    if (!row.at("action_mps2").empty()) {
      ++decisions;
      reward_sum += std::stod(row.at("reward"));
      max_plan_ms = std::max(max_plan_ms, std::stod(row.at("plan_ms")));
      const double a = std::stod(row.at("action_mps2"));
      EXPECT_TRUE(a == -2 || a == -1 || a == 0 || a == 1) << a;
    }
  }
  EXPECT_EQ(decisions, s["planning_steps"].get<int>());
  // The first plan builds the tree; later ones reuse it unless the tracked vehicles changed.
  EXPECT_GE(s["tree_resets"].get<int>(), 1);
  EXPECT_LE(s["tree_resets"].get<int>(), decisions);
  EXPECT_NEAR(s["dt_s"].get<double>() * reward_sum, s["normalized_reward"].get<double>(),
              1e-6 * (1.0 + std::abs(reward_sum)));
  // Rows are sampled every Δt; the summary's minimum is over every SUMO step.
  EXPECT_LE(s["min_ego_speed_mps"].get<double>(), min_speed + 1e-9);
  EXPECT_NEAR(s["planning_ms_max"].get<double>(), max_plan_ms, 1e-9 * (1.0 + max_plan_ms));
  EXPECT_GE(s["planning_ms_max"].get<double>(), s["planning_ms_p95"].get<double>());
  EXPECT_GE(s["planning_ms_p95"].get<double>(), s["planning_ms_median"].get<double>());
  // Each decision's CPU time is at most its wall time, so are their order statistics.
  EXPECT_GT(s["planning_cpu_ms_median"].get<double>(), 0.0);
  EXPECT_GE(s["planning_cpu_ms_p95"].get<double>(), s["planning_cpu_ms_median"].get<double>());
  EXPECT_LE(s["planning_cpu_ms_median"].get<double>(), s["planning_ms_median"].get<double>());
  EXPECT_LE(s["planning_cpu_ms_p95"].get<double>(), s["planning_ms_p95"].get<double>());
  EXPECT_GT(s["peak_rss_mb"].get<double>(), 0.0);
  if (s["reached_goal"].get<bool>()) {
    EXPECT_NEAR(s["time_to_goal_s"].get<double>(), last_time - std::stod(rows.front().at("time_s")),
                0.5 + 1e-9);
  }
  // The other files.
  const auto status = read_json(run.dir / "status.json");
  EXPECT_EQ(status["status"], "done");
  EXPECT_EQ(status["planning_steps"], s["planning_steps"]);
  const auto paths = read_json(run.dir / "paths.json");
  EXPECT_FALSE(paths["paths"].empty());
  const std::string ini = read_text(run.dir / "config.ini");
  EXPECT_NE(ini.find("[planner]"), std::string::npos);
  EXPECT_NE(ini.find("episodes = 3000"), std::string::npos);
  EXPECT_NE(ini.find("[model]"), std::string::npos);
  EXPECT_NE(ini.find("seed = 3"), std::string::npos);
  std::filesystem::remove_all(run.dir);
}

}  // namespace
}  // namespace crossplan::sim::testing

namespace crossplan::sim::testing {
namespace {

// A run killed halfway leaves valid files for the steps done: every complete trajectory line has
// all columns, status.json parses and says how far the run got, and there is no stale summary.
// Killed once status.json reports two planning steps (no wall-clock timing).
TEST(Outputs, KilledRunLeavesValidFiles) {
  const auto dir = fresh_dir("killed");
  BackgroundRun run({"run", scenario_dir("roundabout").string(), "--quiet", "--out", dir.string(),
                     "--set", "planner.episodes=30000"});
  ASSERT_TRUE(run.wait_for_planning_steps(dir, 2)) << "the run ended before its second step";
  run.signal(SIGKILL);
  ASSERT_EQ(run.wait(), 128 + SIGKILL);
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
  const auto state = read_json(dir / "status.json");
  EXPECT_EQ(state["status"], "running");
  EXPECT_GE(state["planning_steps"].get<int>(), 2);
  const std::string text = read_text(dir / "trajectory.csv");
  std::istringstream lines(text);
  std::string line;
  int complete = 0;
  int ego_rows = 0;
  size_t consumed = 0;
  std::ptrdiff_t header_commas = -1;  // every complete row has the header's number of fields
  while (std::getline(lines, line)) {
    consumed += line.size() + 1;
    if (consumed > text.size()) {
      break;  // an unterminated last line may be cut anywhere
    }
    const std::ptrdiff_t commas = std::count(line.begin(), line.end(), ',');
    if (header_commas < 0) {
      header_commas = commas;
      EXPECT_GE(header_commas, 11) << line;
    }
    EXPECT_EQ(commas, header_commas) << line;
    ego_rows += line.find(",ego,ego,") != std::string::npos;
    ++complete;
  }
  EXPECT_GT(complete, 1);
  EXPECT_GE(ego_rows, state["planning_steps"].get<int>() - 1);
  std::filesystem::remove_all(dir);
}

// SIGINT/SIGTERM mid-run: the current step is finished, status.json says "interrupted", the
// summary covers the steps done with outcome "interrupted", and the exit status is 128 + signal.
void expect_clean_interrupt(int signal, const std::string& name) {
  const auto dir = fresh_dir("interrupted_" + name);
  BackgroundRun run({"run", scenario_dir("roundabout").string(), "--quiet", "--out", dir.string(),
                     "--set", "planner.episodes=30000"});
  ASSERT_TRUE(run.wait_for_planning_steps(dir, 2)) << "the run ended before its second step";
  run.signal(signal);
  EXPECT_EQ(run.wait(), 128 + signal);
  const auto state = read_json(dir / "status.json");
  EXPECT_EQ(state["status"], "interrupted");
  const auto summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary["outcome"], "interrupted");
  EXPECT_FALSE(summary["reached_goal"].get<bool>());
  EXPECT_EQ(summary["planning_steps"], state["planning_steps"]);
  EXPECT_GE(summary["planning_steps"].get<int>(), 2);
  int ego_rows = 0;
  for (const auto& row : read_csv(dir / "trajectory.csv")) {
    ego_rows += row.at("role") == "ego" && !row.at("action_mps2").empty();
  }
  EXPECT_EQ(ego_rows, summary["planning_steps"].get<int>());
  std::filesystem::remove_all(dir);
}

TEST(Outputs, SigintEndsTheRunCleanly) {
  expect_clean_interrupt(SIGINT, "int");
}

TEST(Outputs, SigtermEndsTheRunCleanly) {
  expect_clean_interrupt(SIGTERM, "term");
}

}  // namespace
}  // namespace crossplan::sim::testing
