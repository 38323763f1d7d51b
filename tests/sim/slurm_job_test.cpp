// The Slurm job of `crossplan sweep --slurm` (sim/slurm_job.hpp): the generated scripts run by
// bash with a stand-in crossplan binary and a stand-in sbatch that record their arguments, so
// that the oracle is what a shell really passes, quoting included.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/slurm_job.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

using test_support::thrown_message;

namespace fs = std::filesystem;
using testing::read_text;
using testing::shell_quoted;

// A scenario path a shell would mangle unquoted.
const std::string kOddScenario = "/tmp/my scenarios/it's $HOME";

SweepPlan plan_of_three_shards() {
  SweepPlan plan;
  plan.spec.scenarios = {kOddScenario, "/s/threeway"};
  plan.spec.axes = {parse_grid_axis("planner.horizon=3,5"), parse_grid_axis("planner.dt_s=1")};
  plan.spec.seeds = {4, 2};
  plan.spec.fixed_sets = {"run.end_s=20", "model.r_crash=1e4"};
  plan.shards = 3;
  return plan;
}

void write_executable(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  fs::permissions(path, fs::perms::owner_all);
}

// A stand-in for a program: appends its arguments, one per line, then "--", to `log`; exits
// with $FAKE_STATUS_<first argument> (default 0); prints $FAKE_OUT_<n> on its n-th call.
void write_recorder(const fs::path& path, const fs::path& log) {
  write_executable(path, "#!/bin/bash\nprintf '%s\\n' \"$@\" -- >> " + shell_quoted(log.string()) +
                             "\nn=$(grep -c '^--$' " + shell_quoted(log.string()) +
                             ")\nout=FAKE_OUT_$n; [ -n \"${!out:-}\" ] && echo \"${!out}\"\n"
                             "status=FAKE_STATUS_${1//[^A-Za-z0-9_]/_}; exit \"${!status:-0}\"\n");
}

std::vector<std::vector<std::string>> calls_in(const fs::path& log) {
  std::vector<std::vector<std::string>> calls(1);
  std::istringstream in(fs::exists(log) ? read_text(log) : "");
  for (std::string line; std::getline(in, line);) {
    if (line == "--") {
      calls.emplace_back();
    } else {
      calls.back().push_back(line);
    }
  }
  calls.pop_back();
  return calls;
}

int run_bash(const std::string& environment, const fs::path& script) {
  const int status = std::system(
      (environment + " /bin/bash " + shell_quoted(script.string()) + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SlurmJob, ArrayTaskRunsItsShardWithTheSweepsArgumentsQuoted) {
  const fs::path dir = testing::fresh_dir("SlurmJob_shards");
  const fs::path binary = dir / "fake crossplan";
  write_recorder(binary, dir / "calls");
  SlurmOptions options;
  options.cpus_per_task = 4;
  options.time = "1-00:30";
  options.sumo_home = "/usr/share/sumo";
  const SlurmJob job = slurm_job(plan_of_three_shards(), options, binary, "/work/out");
  write_executable(dir / "shards.sbatch", job.shards_script);
  ASSERT_EQ(run_bash("env -u SUMO_HOME SLURM_ARRAY_TASK_ID=1", dir / "shards.sbatch"), 0);
  const auto calls = calls_in(dir / "calls");
  ASSERT_EQ(calls.size(), 1u);
  std::vector<std::string> expected = {"sweep",
                                       "--scenarios",
                                       kOddScenario + ",/s/threeway",
                                       "--grid",
                                       "planner.horizon=3,5",
                                       "--grid",
                                       "planner.dt_s=1",
                                       "--seed-list",
                                       "4,2",
                                       "--set",
                                       "run.end_s=20",
                                       "--set",
                                       "model.r_crash=1e4",
                                       "-j",
                                       "4",
                                       "--out",
                                       "/work/out",
                                       "--shard",
                                       "2/3"};  // array task 1 is shard 2
  EXPECT_EQ(calls[0], expected);
  EXPECT_EQ(sweep_arguments(plan_of_three_shards().spec, "/work/out", 4),
            std::vector<std::string>(expected.begin(), expected.end() - 2));
  // Outside Slurm (no task id) it refuses instead of running a wrong shard.
  EXPECT_EQ(run_bash("env -u SLURM_ARRAY_TASK_ID", dir / "shards.sbatch"), 2);
  EXPECT_EQ(calls_in(dir / "calls").size(), 1u);
}

TEST(SlurmJob, SbatchLinesCarryTheOptions) {
  SlurmOptions options;
  options.partition = "short";
  options.extra_sbatch = {"--account=proj42", "--mem-per-cpu=2G"};
  const SlurmJob job = slurm_job(plan_of_three_shards(), options, "/bin/crossplan", "/w/my_sweep");
  for (const char* line :
       {"#SBATCH --job-name=crossplan-my_sweep\n", "#SBATCH --array=0-2\n",
        "#SBATCH --cpus-per-task=2\n", "#SBATCH --time=02:00:00\n", "#SBATCH --partition=short\n",
        "#SBATCH --account=proj42\n#SBATCH --mem-per-cpu=2G\n", "#SBATCH --chdir=/w/my_sweep\n",
        "#SBATCH --output=/w/my_sweep/slurm/logs/shard-%A_%a.out\n"}) {
    EXPECT_NE(job.shards_script.find(line), std::string::npos) << line << job.shards_script;
  }
  for (const char* line :
       {"#SBATCH --job-name=crossplan-my_sweep-merge\n", "#SBATCH --partition=short\n",
        "#SBATCH --account=proj42\n", "#SBATCH --output=/w/my_sweep/slurm/logs/merge-%j.out\n"}) {
    EXPECT_NE(job.merge_script.find(line), std::string::npos) << line << job.merge_script;
  }
  EXPECT_EQ(job.merge_script.find("--array"), std::string::npos);
  // #SBATCH lines end at the first command: sbatch ignores any after it.
  for (const std::string* script : {&job.shards_script, &job.merge_script}) {
    const std::size_t first_command = script->find("\nset ");
    EXPECT_EQ(script->find("#SBATCH", first_command), std::string::npos) << *script;
  }
  // No partition given: none in the scripts (the cluster's default).
  const SlurmJob plain = slurm_job(plan_of_three_shards(), {}, "/bin/crossplan", "/w/s");
  EXPECT_EQ(plain.shards_script.find("--partition"), std::string::npos);
  EXPECT_EQ(plain.shards_script.find("SUMO_HOME"), std::string::npos);
}

TEST(SlurmJob, MergeJobMergesThenReportsAndFailsWhenRunsAreMissing) {
  const fs::path dir = testing::fresh_dir("SlurmJob_merge");
  const fs::path binary = dir / "crossplan";
  write_recorder(binary, dir / "calls");
  const SlurmJob job = slurm_job(plan_of_three_shards(), {}, binary, "/w/s");
  write_executable(dir / "merge.sbatch", job.merge_script);
  ASSERT_EQ(run_bash("", dir / "merge.sbatch"), 0);
  using Calls = std::vector<std::vector<std::string>>;
  EXPECT_EQ(calls_in(dir / "calls"), (Calls{{"merge", "/w/s"}, {"report", "/w/s"}}));
  fs::remove(dir / "calls");
  // Runs missing (merge exits 1): the report is still written, the job fails.
  EXPECT_EQ(run_bash("FAKE_STATUS_merge=1", dir / "merge.sbatch"), 1);
  EXPECT_EQ(calls_in(dir / "calls"), (Calls{{"merge", "/w/s"}, {"report", "/w/s"}}));
  fs::remove(dir / "calls");
  // Refused (another sweep's files): no report.
  EXPECT_EQ(run_bash("FAKE_STATUS_merge=2", dir / "merge.sbatch"), 2);
  EXPECT_EQ(calls_in(dir / "calls"), (Calls{{"merge", "/w/s"}}));
}

TEST(SlurmJob, SubmitRunsTheArrayThenTheMergeAfterIt) {
  const fs::path dir = testing::fresh_dir("SlurmJob_submit");
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  write_recorder(bin / "sbatch", dir / "calls");
  const SlurmJob job = slurm_job(plan_of_three_shards(), {}, "/bin/crossplan", "/w/s");
  write_executable(dir / "submit.sh", job.submit_script);
  const std::string env = "PATH=" + shell_quoted(bin.string()) + ":/usr/bin:/bin " +
                          "FAKE_OUT_1='4711;cluster' FAKE_OUT_2=4712";
  const std::string out_file = (dir / "out").string();
  const int status =
      std::system(("env " + env + " /bin/bash " + shell_quoted((dir / "submit.sh").string()) +
                   " > " + shell_quoted(out_file))
                      .c_str());
  ASSERT_EQ(status, 0);
  using Calls = std::vector<std::vector<std::string>>;
  EXPECT_EQ(calls_in(dir / "calls"),
            (Calls{{"--parsable", "/w/s/slurm/shards.sbatch"},
                   {"--parsable", "--dependency=afterany:4711", "/w/s/slurm/merge.sbatch"}}));
  const std::string printed = read_text(out_file);
  EXPECT_NE(printed.find("shards job: 4711 (array tasks 0-2)\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("merge job: 4712"), std::string::npos) << printed;
  // No sbatch: a clear refusal.
  EXPECT_EQ(run_bash("PATH=/nonexistent", dir / "submit.sh"), 2);
}

TEST(SlurmJob, OptionsAreCheckedAndShardCountsDefaulted) {
  const fs::path out = "/w/s";
  SlurmOptions o;
  EXPECT_NO_THROW(validate(o, out));
  for (const char* time : {"30", "30:00", "2:00:00", "1-0", "1-02:00", "1-02:00:00", "UNLIMITED"}) {
    o.time = time;
    EXPECT_NO_THROW(validate(o, out)) << time;
  }
  o.time = "2h";
  EXPECT_NE(thrown_message([&] { validate(o, out); }).find("--slurm-time 2h"), std::string::npos);
  o = {};
  o.partition = "short queue";
  EXPECT_NE(thrown_message([&] { validate(o, out); }).find("--slurm-partition"), std::string::npos);
  o = {};
  o.extra_sbatch = {"mem=2G"};
  EXPECT_NE(thrown_message([&] { validate(o, out); }).find("--slurm-sbatch 'mem=2G'"),
            std::string::npos);
  o.extra_sbatch = {"--mem=2G\n#SBATCH --x"};
  EXPECT_THROW(validate(o, out), core::Error);
  o = {};
  EXPECT_NE(thrown_message([&] { validate(o, "/w/my sweep"); }).find("--out /w/my sweep"),
            std::string::npos);
  EXPECT_THROW(validate(o, "/w/100%"), core::Error);
  EXPECT_EQ(default_shards(1), 1);
  EXPECT_EQ(default_shards(8), 1);
  EXPECT_EQ(default_shards(9), 2);
  EXPECT_EQ(default_shards(1000000), 1000);
  EXPECT_EQ(shard_count(o, 20), 3);
  o.shards = 20;
  EXPECT_EQ(shard_count(o, 20), 20);
  o.shards = 21;
  EXPECT_NE(thrown_message([&] { shard_count(o, 20); }).find("--slurm-shards 21"),
            std::string::npos);
  EXPECT_EQ(shell_word("it's"), "'it'\\''s'");
}

}  // namespace
}  // namespace crossplan::sim
