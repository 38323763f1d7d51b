// `crossplan sweep --slurm` and `crossplan merge` through the binary (issue 10): the written job
// array run task by task as Slurm would (bash with SLURM_ARRAY_TASK_ID), the merge job, the
// submission with a stand-in sbatch, and the refusals. A real Slurm runs them in
// slurm_slow_test.cpp.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>

#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;
using testing::read_text;
using testing::run_crossplan;
using testing::shell_quoted;

int run_bash(const std::string& environment, const fs::path& script) {
  const std::string command = environment + " SUMO_HOME=/usr/share/sumo /bin/bash " +
                              shell_quoted(script.string()) + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> sweep_args(const fs::path& out) {
  return {"sweep",   testing::scenario_dir("threeway").string(),
          "--grid",  "planner.horizon=3,5",
          "--seeds", "1",
          "--set",   "planner.episodes=300",
          "--out",   out.string()};
}

TEST(SweepSlurm, WrittenArrayTasksAndMergeJobGiveTheSweepsResults) {
  const fs::path out = testing::fresh_dir("SweepSlurm_job") / "sweep";
  std::vector<std::string> args = sweep_args(out);
  args.insert(args.end(), {"--slurm", "--slurm-shards", "2", "--slurm-cpus", "1"});
  const auto written = run_crossplan(args);
  ASSERT_EQ(written.exit_status, 0) << written.err;
  EXPECT_NE(written.err.find("submit with `bash " + (out / "slurm" / "submit.sh").string()),
            std::string::npos)
      << written.err;
  for (const char* file : {"shards.sbatch", "merge.sbatch", "submit.sh"}) {
    const fs::path path = out / "slurm" / file;
    ASSERT_TRUE(fs::exists(path)) << path;
    EXPECT_NE(fs::status(path).permissions() & fs::perms::owner_exec, fs::perms::none) << path;
  }
  EXPECT_TRUE(fs::is_directory(out / "slurm" / "logs"));  // sbatch does not create it
  EXPECT_TRUE(fs::exists(out / "sweep-plan.json"));
  EXPECT_FALSE(fs::exists(out / "runs"));  // nothing ran here
  const std::string script = read_text(out / "slurm" / "shards.sbatch");
  EXPECT_NE(script.find(std::string(CROSSPLAN_BINARY_DIR) + "/crossplan"), std::string::npos);

  // Task 0 only: the merge names what is missing and exits 1.
  ASSERT_EQ(run_bash("SLURM_ARRAY_TASK_ID=0", out / "slurm" / "shards.sbatch"), 0);
  ASSERT_TRUE(fs::exists(out / "results-shard-1-of-2.csv"));
  auto merged = run_crossplan({"merge", out.string()});
  EXPECT_EQ(merged.exit_status, 1) << merged.err;
  EXPECT_NE(merged.err.find("1 of 2 runs"), std::string::npos) << merged.err;
  EXPECT_NE(merged.err.find("shard 2/2 (array task 1): no results-shard-2-of-2.csv"),
            std::string::npos)
      << merged.err;
  EXPECT_NE(merged.err.find("threeway__planner.horizon=5__seed1"), std::string::npos);

  // Task 1, then the merge job: complete, in plan order, and the report written.
  ASSERT_EQ(run_bash("SLURM_ARRAY_TASK_ID=1", out / "slurm" / "shards.sbatch"), 0);
  ASSERT_EQ(run_bash("", out / "slurm" / "merge.sbatch"), 0);
  const auto rows = read_csv(out / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("id"), "threeway__planner.horizon=3__seed1");
  EXPECT_EQ(rows[1].at("id"), "threeway__planner.horizon=5__seed1");
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("exit_code"), "0") << row.at("error");
  }
  EXPECT_EQ(read_csv(out / "summary.csv").size(), 2u);
  const std::string results = read_text(out / "results.csv");
  merged = run_crossplan({"merge", out.string()});
  EXPECT_EQ(merged.exit_status, 0) << merged.err;
  EXPECT_NE(merged.err.find("2 of 2 runs"), std::string::npos) << merged.err;
  EXPECT_EQ(read_text(out / "results.csv"), results);  // idempotent

  // A shard of another sweep into the same directory is refused before it runs anything.
  std::vector<std::string> other = sweep_args(out);
  other[5] = "2";  // --seeds 2
  other.insert(other.end(), {"--shard", "1/2"});
  const auto refused = run_crossplan(other);
  EXPECT_EQ(refused.exit_status, 2);
  EXPECT_NE(refused.err.find("holds another sweep"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("the seeds differ"), std::string::npos) << refused.err;
}

TEST(SweepSlurm, SubmitRunsSbatchAndPrintsTheJobIds) {
  const fs::path dir = testing::fresh_dir("SweepSlurm_submit");
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  // A stand-in sbatch: records its arguments and answers like `sbatch --parsable`.
  std::ofstream(bin / "sbatch") << "#!/bin/bash\necho \"$*\" >> " +
                                       shell_quoted((dir / "calls").string()) + "\nn=$(wc -l < " +
                                       shell_quoted((dir / "calls").string()) +
                                       ")\necho $((900 + n))\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  std::vector<std::string> args = sweep_args(dir / "sweep");
  args.insert(args.end(), {"--slurm", "--submit", "--slurm-partition", "short", "--slurm-sbatch",
                           "--mem-per-cpu=1G", "--slurm-time", "0:30:00"});
  const auto submitted = run_crossplan(args);
  setenv("PATH", path.c_str(), 1);
  ASSERT_EQ(submitted.exit_status, 0) << submitted.err;
  EXPECT_NE(submitted.out.find("shards job: 901 (array tasks 0-0)"), std::string::npos)
      << submitted.out;
  EXPECT_NE(submitted.out.find("merge job: 902"), std::string::npos) << submitted.out;
  const std::string calls = read_text(dir / "calls");
  EXPECT_NE(calls.find("--dependency=afterany:901 " + (dir / "sweep/slurm/merge.sbatch").string()),
            std::string::npos)
      << calls;
  const std::string script = read_text(dir / "sweep" / "slurm" / "shards.sbatch");
  for (const char* line : {"#SBATCH --array=0-0\n", "#SBATCH --partition=short\n",
                           "#SBATCH --mem-per-cpu=1G\n", "#SBATCH --time=0:30:00\n"}) {
    EXPECT_NE(script.find(line), std::string::npos) << line;
  }
}

TEST(SweepSlurm, BadCombinationsAreRefusedNamingTheOption) {
  const fs::path out = testing::fresh_dir("SweepSlurm_bad") / "sweep";
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = sweep_args(out);
    args.insert(args.end(), extra.begin(), extra.end());
    return run_crossplan(args);
  };
  auto r = with({"--submit"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--submit needs --slurm"), std::string::npos) << r.err;
  r = with({"--slurm-partition", "x"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--slurm-partition needs --slurm"), std::string::npos) << r.err;
  r = with({"--slurm", "--shard", "1/2"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--slurm-shards"), std::string::npos) << r.err;
  r = with({"--slurm", "--slurm-shards", "3"});  // 2 runs
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--slurm-shards 3: more shards than the 2 runs"), std::string::npos)
      << r.err;
  r = with({"--slurm", "--slurm-time", "soon"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--slurm-time soon"), std::string::npos) << r.err;
  r = with({"--slurm", "--slurm-cpus", "0"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--slurm-cpus"), std::string::npos) << r.err;
  r = run_crossplan({"merge", out.parent_path().string()});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("sweep-plan.json is missing"), std::string::npos) << r.err;
  r = run_crossplan({"merge"});
  EXPECT_EQ(r.exit_status, 2);
}

}  // namespace
}  // namespace crossplan::sim
