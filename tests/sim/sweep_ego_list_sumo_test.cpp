// `crossplan sweep --ego-list FILE` for real (issue 10): each line runs as `crossplan run --sumocfg
// F --ego E [--junctions J]`; resume and sharding (then `crossplan merge`) work as for scenario
// directories; a bad line is refused naming the file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;
using testing::run_crossplan;

using Row = std::map<std::string, std::string>;

std::map<std::string, Row> rows_by_id(const fs::path& csv) {
  std::map<std::string, Row> out;
  for (const auto& row : read_csv(csv)) {
    out[row.at("id")] = row;
  }
  return out;
}

TEST(SweepEgoList, RunsEachCaseAsCrossplanRunAndResumesAndShards) {
  const fs::path dir = testing::fresh_dir("SweepEgoList");
  const fs::path list = dir / "egos.txt";
  std::ofstream(list) << "# two bundled junctions by their sumocfg\n"
                      << (testing::scenario_dir("threeway") / "threeway.sumocfg").string()
                      << " ego C\n"
                      << (testing::scenario_dir("fourway") / "fourway.sumocfg").string()
                      << "  ego   # the default junctions\n";
  const std::vector<std::string> sweep = {"sweep", "--ego-list", list.string(),         "--seeds",
                                          "1",     "--set",      "planner.episodes=300"};
  std::vector<std::string> local = sweep;
  local.insert(local.end(), {"-j", "2", "--out", (dir / "local").string()});
  const auto first = run_crossplan(local);
  ASSERT_EQ(first.exit_status, 0) << first.err;
  const auto rows = rows_by_id(dir / "local" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  const Row& threeway = rows.at("threeway-ego-C__seed1");
  EXPECT_EQ(threeway.at("scenario"), "threeway-ego-C");
  EXPECT_EQ(threeway.at("sumocfg"),
            (testing::scenario_dir("threeway") / "threeway.sumocfg").string());
  EXPECT_EQ(threeway.at("ego"), "ego");
  EXPECT_EQ(threeway.at("junctions"), "C");
  EXPECT_EQ(rows.at("fourway-ego__seed1").at("junctions"), "");
  for (const auto& [id, row] : rows) {
    EXPECT_EQ(row.at("exit_code"), "0") << id << ": " << row.at("error");
  }

  // The oracle: the same run by hand.
  const fs::path by_hand = dir / "by_hand";
  const auto run = run_crossplan({"run", "--sumocfg",
                                  (testing::scenario_dir("threeway") / "threeway.sumocfg").string(),
                                  "--ego", "ego", "--junctions", "C", "--seed", "1", "--set",
                                  "planner.episodes=300", "--out", by_hand.string(), "--quiet"});
  ASSERT_EQ(run.exit_status, 0) << run.err;
  const auto summary = testing::read_json(by_hand / "summary.json");
  EXPECT_EQ(threeway.at("outcome"), summary["outcome"].get<std::string>());
  EXPECT_EQ(threeway.at("planning_steps"), summary["planning_steps"].dump());
  EXPECT_EQ(threeway.at("normalized_reward"), summary["normalized_reward"].dump());

  // Rerun: resumes, nothing new.
  const auto again = run_crossplan(local);
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_NE(again.err.find("2 already in"), std::string::npos) << again.err;
  EXPECT_EQ(read_csv(dir / "local" / "results.csv").size(), 2u);

  // Two shards and the merge: the same rows.
  const fs::path sharded = dir / "sharded";
  for (const char* shard : {"1/2", "2/2"}) {
    std::vector<std::string> args = sweep;
    args.insert(args.end(), {"-j", "1", "--out", sharded.string(), "--shard", shard});
    const auto part = run_crossplan(args);
    ASSERT_EQ(part.exit_status, 0) << part.err;
  }
  const auto merged = run_crossplan({"merge", sharded.string()});
  ASSERT_EQ(merged.exit_status, 0) << merged.err;
  const auto merged_rows = read_csv(sharded / "results.csv");
  ASSERT_EQ(merged_rows.size(), 2u);
  EXPECT_EQ(merged_rows[0].at("id"), "threeway-ego-C__seed1");  // plan order: the list's
  for (const auto& row : merged_rows) {
    const Row& want = rows.at(row.at("id"));
    for (const char* column : {"sumocfg", "ego", "junctions", "outcome", "normalized_reward"}) {
      EXPECT_EQ(row.at(column), want.at(column)) << row.at("id") << " " << column;
    }
  }

  // A changed list is another sweep for that directory.
  std::ofstream(list, std::ios::app)
      << (testing::scenario_dir("threeway") / "threeway.sumocfg").string() << " ego\n";
  std::vector<std::string> changed = sweep;
  changed.insert(changed.end(), {"--out", sharded.string(), "--shard", "1/2"});
  const auto refused = run_crossplan(changed);
  EXPECT_EQ(refused.exit_status, 2) << refused.err;
  EXPECT_NE(refused.err.find("the --ego-list cases differ"), std::string::npos) << refused.err;
}

// The traffic mode, a [scenario] key, is also a --set key of `crossplan run`, so a sweep (here
// of an ego list, which has no scenario.ini) can sweep it.
TEST(SweepEgoList, SweepsTheTrafficModeAsScenarioTraffic) {
  const fs::path dir = testing::fresh_dir("SweepEgoList_traffic");
  std::ofstream(dir / "egos.txt")
      << (testing::scenario_dir("threeway") / "threeway.sumocfg").string() << " ego C\n";
  const auto r =
      run_crossplan({"sweep", "--ego-list", (dir / "egos.txt").string(), "--grid",
                     "scenario.traffic=interactive,replay", "--set", "planner.episodes=300", "-j",
                     "2", "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = read_csv(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("traffic"), row.at("scenario.traffic")) << row.at("id");  // summary.json's
  }
  const auto bad = run_crossplan({"run", testing::scenario_dir("threeway").string(), "--set",
                                  "scenario.traffic=bogus", "--out", (dir / "bad").string()});
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("--set scenario.traffic 'bogus': expected interactive or replay"),
            std::string::npos)
      << bad.err;
  const auto both =
      run_crossplan({"run", testing::scenario_dir("threeway").string(), "--traffic", "replay",
                     "--set", "scenario.traffic=replay", "--out", (dir / "both").string()});
  EXPECT_EQ(both.exit_status, 2);
  EXPECT_NE(both.err.find("not both"), std::string::npos) << both.err;
}

// A bare sumocfg has no scenario.ini for its time limit either: `--set scenario.end_s` (and
// scenario.ego_speed_mps) are run settings too, so a sweep of an ego list can set or sweep them.
TEST(SweepEgoList, SweepsTheTimeLimitAsScenarioEndS) {
  const fs::path dir = testing::fresh_dir("SweepEgoList_end_s");
  std::ofstream(dir / "egos.txt")
      << (testing::scenario_dir("threeway") / "threeway.sumocfg").string() << " ego C\n";
  const auto r = run_crossplan({"sweep", "--ego-list", (dir / "egos.txt").string(), "--grid",
                                "scenario.end_s=1,60", "--set", "planner.episodes=300", "-j", "2",
                                "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = read_csv(dir / "out" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    // 1 s after the handover the ego has not crossed the threeway yet; in 60 s it has.
    EXPECT_EQ(row.at("outcome"), row.at("scenario.end_s") == "1" ? "timeout" : "goal")
        << row.at("id");
  }
  const auto bad = run_crossplan({"run", testing::scenario_dir("threeway").string(), "--set",
                                  "scenario.end_s=0", "--out", (dir / "bad").string()});
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("--set scenario.end_s"), std::string::npos) << bad.err;
  const auto ego = run_crossplan({"run", testing::scenario_dir("threeway").string(), "--set",
                                  "scenario.ego=foe1", "--out", (dir / "ego").string()});
  EXPECT_EQ(ego.exit_status, 2);
  EXPECT_NE(ego.err.find("scenario.ego cannot be set here"), std::string::npos) << ego.err;
}

TEST(SweepEgoList, ABadListIsRefusedNamingFileAndLine) {
  const fs::path dir = testing::fresh_dir("SweepEgoList_bad");
  std::ofstream(dir / "egos.txt") << "# comment\nmissing.sumocfg ego\n";
  const auto r = run_crossplan(
      {"sweep", "--ego-list", (dir / "egos.txt").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find((dir / "egos.txt").string() + ":2: missing.sumocfg: no such file"),
            std::string::npos)
      << r.err;
  const auto both =
      run_crossplan({"sweep", testing::scenario_dir("threeway").string(), "--ego-list",
                     (dir / "egos.txt").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(both.exit_status, 2);
  EXPECT_NE(both.err.find("give one of SCENARIO_DIR, --scenarios and --ego-list"),
            std::string::npos)
      << both.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace
}  // namespace crossplan::sim
