// `crossplan study paper` for real (issue 10): the Table 1 configuration is in all four parts; it
// runs once per seed and Δt and the other parts reuse it (same rows, runs/<id> a link to it).
// And `crossplan run --replay-cache DIR`, which the study's parts share.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <set>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;
using testing::run_crossplan;

// The row without the columns that measure the computer rather than the run.
std::map<std::string, std::string> outcome_columns(std::map<std::string, std::string> row) {
  for (const char* timing :
       {"id", "planner.horizon", "planner.ucb_c", "planner.particles", "planner.episodes",
        "planning_ms_median", "planning_ms_p95", "planning_ms_max", "planning_cpu_ms_median",
        "planning_cpu_ms_p95", "realtime_factor", "peak_rss_mb", "startup_s"}) {
    row.erase(timing);
  }
  return row;
}

TEST(StudyCommand, RunsTheTable1ConfigurationOncePerSeedAndTimestep) {
  const fs::path out = testing::fresh_dir("StudyCommand_Reuse");
  const auto study = run_crossplan({"study", "paper", testing::scenario_dir("threeway").string(),
                                    "--seeds", "1", "-j", "2", "--out", out.string()});
  ASSERT_EQ(study.exit_status, 0) << study.err;
  // Table 1: N 5, c 20000, n_par 300, n_ep 3000; horizon runs first and does them.
  const std::map<std::string, std::pair<std::string, std::string>> parts = {
      {"horizon", {"planner.horizon", "5"}},
      {"ucb_c", {"planner.ucb_c", "20000"}},
      {"particles", {"planner.particles", "300"}},
      {"episodes", {"planner.episodes", "3000"}}};
  std::map<std::string, std::map<std::string, std::string>> table1_by_dt;  // from horizon
  for (const auto& row : read_csv(out / "horizon" / "results.csv")) {
    if (row.at("planner.horizon") == "5") {
      table1_by_dt[row.at("planner.dt_s")] = outcome_columns(row);
    }
  }
  ASSERT_EQ(table1_by_dt.size(), 3u);
  int reused = 0;
  int ran = 0;
  for (const auto& [part, center] : parts) {
    const auto rows = read_csv(out / part / "results.csv");
    EXPECT_EQ(rows.size(), part == "ucb_c" ? 18u : 15u) << part;
    for (const auto& row : rows) {
      EXPECT_EQ(row.at("exit_code"), "0") << row.at("id") << ": " << row.at("error");
      const fs::path dir = out / part / "runs" / row.at("id");
      ASSERT_TRUE(fs::is_regular_file(dir / "summary.json")) << dir;
      const bool is_center = row.at(center.first) == center.second;
      if (fs::is_symlink(dir)) {
        ++reused;
        EXPECT_TRUE(is_center && part != "horizon") << dir;
        EXPECT_EQ(outcome_columns(row), table1_by_dt.at(row.at("planner.dt_s"))) << dir;
        EXPECT_EQ(fs::canonical(dir),
                  fs::canonical(out / "horizon" / "runs" / fs::read_symlink(dir).filename()));
      } else {
        ++ran;
      }
    }
  }
  EXPECT_EQ(reused, 9);  // 3 parts × 3 Δt
  EXPECT_EQ(ran, 54);
  // tools/study_tables prints one Markdown table per part, a row per value, a column per Δt.
  const fs::path tables = out / "tables.md";
  const std::string command =
      "/usr/bin/python3 " +
      testing::shell_quoted(std::string(CROSSPLAN_SOURCE_DIR) + "/tools/study_tables") + " " +
      testing::shell_quoted(out.string()) + " > " + testing::shell_quoted(tables.string());
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string text = testing::read_text(tables);
  for (const char* expected :
       {"**horizon**", "**ucb_c**", "**particles**", "**episodes**",
        "| planner.ucb_c | Δt = 1 s | Δt = 0.5 s | Δt = 0.25 s |", "| 50000 | "}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\n" << text;
  }
  // Rerunning resumes: nothing runs again, nothing is added.
  const auto again = run_crossplan({"study", "paper", testing::scenario_dir("threeway").string(),
                                    "--seeds", "1", "-j", "2", "--out", out.string()});
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(read_csv(out / "ucb_c" / "results.csv").size(), 18u);
}

TEST(RunCommand, ReplayCacheOptionPutsTheRecordingThere) {
  const fs::path root = testing::fresh_dir("RunCommand_ReplayCache");
  const fs::path cache = root / "shared_cache";
  for (const char* name : {"a", "b"}) {
    const auto run = run_crossplan({"run", testing::scenario_dir("threeway").string(), "--traffic",
                                    "replay", "--quiet", "--replay-cache", cache.string(), "--out",
                                    (root / "runs" / name).string()});
    ASSERT_EQ(run.exit_status, 0) << run.err;
  }
  EXPECT_FALSE(fs::exists(root / "runs" / "replay_cache"));
  std::set<fs::path> recordings;
  for (const auto& entry : fs::directory_iterator(cache)) {
    recordings.insert(entry.path().filename());
  }
  EXPECT_EQ(recordings.size(), 1u);  // one recording, the second run read it
  const auto a = testing::read_json(root / "runs" / "a" / "summary.json");
  const auto b = testing::read_json(root / "runs" / "b" / "summary.json");
  EXPECT_EQ(a["normalized_reward"], b["normalized_reward"]);
  EXPECT_EQ(a["replay_max_error_m"], b["replay_max_error_m"]);
}

}  // namespace
}  // namespace crossplan::sim
