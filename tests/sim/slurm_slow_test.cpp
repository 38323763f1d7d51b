// `crossplan sweep --slurm --submit` on a real Slurm (issue 10): a one-node cluster on localhost
// (support/local_slurm.hpp, Debian's slurm-wlm and munge) runs the sweep's job array and its merge
// job; the merged results.csv must equal the local `-j 2` run of the same sweep row for row, in
// every column but those that measure this machine's speed (kMachineColumns).
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <set>

#include "crossplan/sim/sweep_plan.hpp"
#include "sim/support/local_slurm.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;
using testing::read_text;
using testing::run_crossplan;

// Columns that measure this machine (wall time, memory), not the run; all others must be equal.
const std::set<std::string> kMachineColumns = {
    "planning_ms_median",  "planning_ms_p95", "planning_ms_max", "planning_cpu_ms_median",
    "planning_cpu_ms_p95", "realtime_factor", "peak_rss_mb",     "startup_s"};

// The job id from submit.sh's line "<which> job: ID ...", or "".
std::string job_id(const std::string& printed, const std::string& which) {
  std::smatch m;
  if (!std::regex_search(printed, m, std::regex(which + " job: ([0-9]+)"))) {
    return "";
  }
  return m[1].str();
}

std::string logs_of(const fs::path& dir) {
  std::string text;
  if (fs::is_directory(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) {
      text.append("---- ").append(entry.path().string()).append("\n");
      text.append(read_text(entry.path()));
    }
  }
  return text;
}

using Rows = std::vector<std::map<std::string, std::string>>;

std::map<std::string, std::map<std::string, std::string>> by_id(const Rows& rows) {
  std::map<std::string, std::map<std::string, std::string>> out;
  for (const auto& row : rows) {
    out[row.at("id")] = row;
  }
  return out;
}

TEST(Slurm, SweepSubmittedToARealSlurmEqualsTheLocalRun) {
  if (::geteuid() != 0) {
    GTEST_SKIP() << "needs root: slurmd runs the jobs (CI runs as root)";
  }
  const auto started = std::chrono::steady_clock::now();
  const fs::path root = testing::fresh_dir("Slurm_sweep");
  std::optional<testing::LocalSlurm> slurm;
  try {
    slurm.emplace(root / "cluster");
  } catch (const std::runtime_error& e) {
    FAIL() << "cannot start a one-node Slurm on localhost: " << e.what();
  }
  // 2 values × 2 seeds on the smallest scenario, a small budget per step.
  const std::vector<std::string> sweep = {
      "sweep",   canonical_scenario(testing::scenario_dir("threeway").string()),
      "--grid",  "planner.horizon=3,5",
      "--seeds", "2",
      "--set",   "planner.episodes=300"};
  std::vector<std::string> local = sweep;
  local.insert(local.end(), {"-j", "2", "--out", (root / "local").string()});
  const auto local_run = run_crossplan(local);
  ASSERT_EQ(local_run.exit_status, 0) << local_run.err;

  const fs::path out = root / "on_slurm";
  std::vector<std::string> submit = sweep;
  submit.insert(submit.end(), {"--out", out.string(), "--slurm", "--submit", "--slurm-shards", "2",
                               "--slurm-cpus", "1", "--slurm-time", "20"});
  const auto submitted = run_crossplan(submit);
  ASSERT_EQ(submitted.exit_status, 0) << submitted.out << submitted.err << slurm->logs();
  const std::string shards = job_id(submitted.out, "shards");
  const std::string merge = job_id(submitted.out, "merge");
  ASSERT_FALSE(shards.empty() || merge.empty()) << submitted.out;

  // The condition: the merge job (afterany on every shard task) has ended. The limit only
  // guards against a hang; 4 runs of a few seconds each take far less.
  const std::string merge_state = slurm->wait_for_job(merge, 900.0);
  const std::string shard_states = slurm->job_states(shards);
  const std::string diagnosis =
      "shards: " + shard_states + "\n" + logs_of(out / "slurm" / "logs") + slurm->logs();
  ASSERT_EQ(merge_state, "COMPLETED") << diagnosis;
  EXPECT_EQ(shard_states, "COMPLETED COMPLETED") << diagnosis;

  const Rows expected = read_csv(root / "local" / "results.csv");
  const Rows merged = read_csv(out / "results.csv");
  ASSERT_EQ(expected.size(), 4u);
  ASSERT_EQ(merged.size(), expected.size()) << diagnosis;
  const auto want_by_id = by_id(expected);
  for (const auto& row : merged) {
    ASSERT_EQ(want_by_id.count(row.at("id")), 1u) << row.at("id");
    const auto& want = want_by_id.at(row.at("id"));
    ASSERT_EQ(row.size(), want.size()) << row.at("id");
    for (const auto& [column, value] : want) {
      ASSERT_EQ(row.count(column), 1u) << column;
      if (kMachineColumns.count(column) == 0) {
        EXPECT_EQ(row.at(column), value) << row.at("id") << " " << column;
      }
    }
    EXPECT_EQ(row.at("exit_code"), "0") << row.at("error");
  }
  EXPECT_EQ(by_id(merged).size(), merged.size());                    // no run twice
  EXPECT_EQ(read_csv(out / "summary.csv").size(), 2u) << diagnosis;  // the merge job's report
  std::cerr << "Slurm test: " << merged.size() << " runs, submitted as jobs " << shards << " and "
            << merge << ", test took "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s\n";
}

}  // namespace
}  // namespace crossplan::sim
