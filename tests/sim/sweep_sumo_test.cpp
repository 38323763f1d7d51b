// `crossplan sweep` for real (issue 10): one process per run, failures recorded, resume after a
// rerun and after a SIGTERM without a duplicate or a lost row.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "crossplan/sim/sweep_results.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;
using testing::run_crossplan;

std::vector<std::string> ids_of(const fs::path& csv) {
  std::vector<std::string> ids;
  for (const auto& row : read_csv(csv)) {
    ids.push_back(row.at("id"));
  }
  return ids;
}

TEST(SweepCommand, RecordsFailuresAndResumesWithoutDuplicates) {
  const fs::path out = testing::fresh_dir("SweepCommand_Failures");
  const std::vector<std::string> args = {"sweep",   testing::scenario_dir("threeway").string(),
                                         "--grid",  "planner.horizon=3,5",
                                         "--grid",  "model.r_crash=10000,-1",
                                         "--seeds", "1",
                                         "-j",      "2",
                                         "--out",   out.string()};
  const auto first = run_crossplan(args);
  EXPECT_EQ(first.exit_status, 1) << first.err;  // the r_crash = -1 runs fail
  const auto rows = read_csv(out / "results.csv");
  ASSERT_EQ(rows.size(), 4u) << first.err;
  std::set<std::string> ids;
  for (const auto& row : rows) {
    ids.insert(row.at("id"));
    if (row.at("model.r_crash") == "-1") {
      EXPECT_EQ(row.at("exit_code"), "2");
      EXPECT_NE(row.at("error").find("model.r_crash"), std::string::npos) << row.at("error");
      EXPECT_EQ(row.at("outcome"), "");
    } else {
      EXPECT_EQ(row.at("exit_code"), "0");
      EXPECT_EQ(row.at("error"), "");
      EXPECT_EQ(row.at("outcome"), "goal");
      // The row is the run's own summary.json.
      const auto summary = testing::read_json(out / "runs" / row.at("id") / "summary.json");
      EXPECT_EQ(row.at("planning_steps"), summary["planning_steps"].dump());
    }
  }
  EXPECT_EQ(ids.size(), 4u);
  // The report: one configuration per grid point, the failed ones counted as failed.
  const auto report = run_crossplan({"report", out.string()});
  ASSERT_EQ(report.exit_status, 0) << report.err;
  const auto configurations = read_csv(out / "summary.csv");
  ASSERT_EQ(configurations.size(), 4u);
  for (const auto& c : configurations) {
    EXPECT_EQ(c.at("runs"), "1");
    EXPECT_EQ(c.at("failed"), c.at("model.r_crash") == "-1" ? "1" : "0");
  }
  // tools/plot_sweep draws it: one figure per swept key and the runtime table.
  const std::string plot =
      "/usr/bin/python3 " +
      testing::shell_quoted(std::string(CROSSPLAN_SOURCE_DIR) + "/tools/plot_sweep") + " " +
      testing::shell_quoted(out.string()) + " > /dev/null";
  ASSERT_EQ(std::system(plot.c_str()), 0);
  for (const char* file :
       {"reward_vs_planner.horizon.png", "reward_vs_model.r_crash.png", "runtime.md"}) {
    ASSERT_TRUE(fs::exists(out / file)) << file;
    EXPECT_GT(fs::file_size(out / file), 100u) << file;
  }
  const auto second = run_crossplan(args);
  EXPECT_EQ(second.exit_status, 0) << second.err;
  EXPECT_NE(second.err.find("4 already in"), std::string::npos) << second.err;
  EXPECT_EQ(read_csv(out / "results.csv").size(), 4u);
  // Bad sweeps name the culprit.
  auto bad = run_crossplan({"sweep", testing::scenario_dir("threeway").string(), "--grid",
                            "planner.horizon", "--out", out.string()});
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("planner.horizon"), std::string::npos) << bad.err;
  bad = run_crossplan({"sweep", testing::scenario_dir("threeway").string(), "--grid",
                       "model.r_crash=1", "--out", out.string()});
  EXPECT_EQ(bad.exit_status, 2);  // another sweep's results.csv
  EXPECT_NE(bad.err.find("another sweep"), std::string::npos) << bad.err;
}

// Two sweeps into one DIR at once: the second used to fail each run ("output directory in use"),
// record it as failed beside the first one's rows, and a resume then skipped it. Now the results
// file is locked by its writer (here this test process stands for a running sweep) and a second
// sweep is refused before it runs or writes anything; once the lock is free it runs.
TEST(SweepCommand, ASecondSweepIntoTheSameResultsFileIsRefusedWhileTheFirstHoldsIt) {
  const fs::path out = testing::fresh_dir("SweepCommand_Locked");
  const std::vector<std::string> args = {"sweep",   testing::scenario_dir("threeway").string(),
                                         "--grid",  "planner.horizon=3",
                                         "--seeds", "1",
                                         "--out",   out.string()};
  auto running = lock_results(out / "results.csv");
  const auto refused = run_crossplan(args);
  EXPECT_EQ(refused.exit_status, 2) << refused.err;
  EXPECT_NE(refused.err.find("is in use by another sweep"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("crossplan pid"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out / "results.csv"));
  EXPECT_FALSE(fs::exists(out / "runs"));
  running.reset();
  const auto second = run_crossplan(args);
  ASSERT_EQ(second.exit_status, 0) << second.err;
  EXPECT_EQ(ids_of(out / "results.csv").size(), 1u);
  EXPECT_FALSE(fs::exists(out / ".results.csv.lock"));  // removed by the sweep that held it
}

TEST(SweepCommand, ResumesAfterSigtermWithNoDuplicateAndNoLostRow) {
  const fs::path out = testing::fresh_dir("SweepCommand_Resume");
  const std::vector<std::string> args = {
      "sweep",     testing::scenario_dir("threeway").string(), "--seeds", "6", "-j", "1", "--out",
      out.string()};
  std::vector<std::string> before;
  {
    testing::BackgroundRun sweep(args);
    // Wait (no time limit: ctest's timeout is the backstop) for two finished rows.
    while (true) {
      if (fs::exists(out / "results.csv") && read_csv(out / "results.csv").size() >= 2) {
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    sweep.signal(SIGTERM);
    const int status = sweep.wait();
    EXPECT_TRUE(status == 143 || status == 0) << status;  // 0: it had finished anyway
    before = ids_of(out / "results.csv");
  }
  ASSERT_GE(before.size(), 2u);
  const auto resumed = run_crossplan(args);
  EXPECT_EQ(resumed.exit_status, 0) << resumed.err;
  const std::vector<std::string> after = ids_of(out / "results.csv");
  ASSERT_EQ(after.size(), 6u) << resumed.err;
  EXPECT_EQ(std::set<std::string>(after.begin(), after.end()).size(), 6u);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(after[i], before[i]);  // rows written before the signal are kept as they were
  }
  for (const auto& row : read_csv(out / "results.csv")) {
    EXPECT_EQ(row.at("exit_code"), "0") << row.at("id") << ": " << row.at("error");
  }
}

}  // namespace
}  // namespace crossplan::sim

namespace crossplan::sim {
namespace {

// Whether /proc/<pid>/environ holds `entry` ("KEY=VALUE"); false once the process is gone.
bool environment_has(int pid, const std::string& entry) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
  for (std::string item; std::getline(in, item, '\0');) {
    if (item.find(entry) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// The sweep re-executes itself once with glibc's malloc on transparent huge pages
// (src/app/huge_page_heap.hpp), which its forked runs inherit; CROSSPLAN_NO_HUGE_PAGES=1 keeps
// normal pages. Either way the runs are the same runs.
TEST(SweepCommand, RunsItsRunsWithAHugePageHeapUnlessTurnedOff) {
  std::map<std::string, std::vector<std::string>> outcomes;
  for (const bool huge : {true, false}) {
    const fs::path out =
        testing::fresh_dir(std::string("SweepCommand_HugePages") + (huge ? "On" : "Off"));
    if (!huge) {
      setenv("CROSSPLAN_NO_HUGE_PAGES", "1", 1);
    }
    bool seen = false;
    {
      testing::BackgroundRun sweep({"sweep", testing::scenario_dir("threeway").string(), "--seeds",
                                    "3", "-j", "1", "--out", out.string()});
      // Until the last row is in (no time limit: ctest's timeout is the backstop).
      while (!fs::exists(out / "results.csv") || read_csv(out / "results.csv").size() < 3) {
        seen = seen || environment_has(sweep.pid(), "glibc.malloc.hugetlb=1");
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      EXPECT_EQ(sweep.wait(), 0);
    }
    unsetenv("CROSSPLAN_NO_HUGE_PAGES");
    EXPECT_EQ(seen, huge);
    for (const auto& row : read_csv(out / "results.csv")) {
      outcomes[row.at("id")].push_back(row.at("outcome") + " " + row.at("normalized_reward") + " " +
                                       row.at("planning_steps"));
    }
  }
  ASSERT_EQ(outcomes.size(), 3u);
  for (const auto& [id, both] : outcomes) {
    ASSERT_EQ(both.size(), 2u) << id;
    EXPECT_EQ(both[0], both[1]) << id;
  }
}

}  // namespace
}  // namespace crossplan::sim
