// `crossplan merge` (sim/sweep_merge.hpp) and the plan file (sim/sweep_plan.hpp) on hand-made
// shard tables: rows in plan order, a shard that died halfway kept and its missing runs named,
// idempotence, and the refusal of files of another sweep.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"
#include "crossplan/sim/sweep_merge.hpp"
#include "crossplan/sim/sweep_plan.hpp"
#include "crossplan/sim/sweep_results.hpp"
#include "sim/support/run_binary.hpp"

namespace crossplan::sim {
namespace {

using test_support::thrown_message;

namespace fs = std::filesystem;
using testing::read_text;

// 2 values × 3 seeds = 6 runs in 2 shards: shard 1 holds runs 0, 2, 4; shard 2 runs 1, 3, 5.
SweepSpec six_runs() {
  SweepSpec spec;
  spec.scenarios = {"/scenarios/threeway"};
  spec.axes = {parse_grid_axis("planner.horizon=3,5")};
  spec.seeds = {1, 2, 3};
  spec.fixed_sets = {"run.end_s=20"};
  return spec;
}

fs::path shard_file(const fs::path& dir, int i, int n = 2) {
  return dir / ("results-shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv");
}

// Appends run k of the plan to `file` with SweepResults (a failed run for seed 3).
void append(const fs::path& file, const SweepSpec& spec, std::size_t k) {
  SweepResults results(file, spec.grid_keys());
  const SweepRun run = spec.runs().at(k);
  if (run.seed == 3) {
    results.append(run, 2, "error: something", nullptr);
  } else {
    results.append(run, 0, "", {{"outcome", "goal"}, {"normalized_reward", -1.0 * double(k)}});
  }
}

std::vector<std::string> ids_in(const fs::path& csv) {
  std::vector<std::string> ids;
  for (const auto& [id, line] : read_results_table(csv).rows) {
    ids.push_back(id);
  }
  return ids;
}

TEST(SweepMerge, KeepsAHalfDeadShardNamesWhatIsMissingAndIsIdempotent) {
  const fs::path dir = testing::fresh_dir("SweepMerge_half");
  const SweepSpec spec = six_runs();
  const auto runs = spec.runs();
  check_or_record_plan(dir, spec, 2);
  for (const std::size_t k : {4u, 0u, 2u}) {  // finishing order differs from plan order
    append(shard_file(dir, 1), spec, k);
  }
  append(shard_file(dir, 2), spec, 1);
  {  // shard 2 was killed while writing its second row
    std::ofstream cut(shard_file(dir, 2), std::ios::app | std::ios::binary);
    cut << runs[3].id << ",/scenarios/threeway,5,2,0";
  }
  const auto shard2_size = fs::file_size(shard_file(dir, 2));

  const MergeReport report = merge_shards(dir);
  EXPECT_FALSE(report.complete());
  EXPECT_EQ(report.planned, 6u);
  EXPECT_EQ(report.merged, 4u);
  EXPECT_EQ(report.failed, 1u);  // run 2 (seed 3)
  ASSERT_EQ(report.per_shard.size(), 2u);
  EXPECT_TRUE(report.per_shard[0].missing.empty());
  EXPECT_TRUE(report.per_shard[1].partial_last_line);
  EXPECT_EQ(report.per_shard[1].missing, (std::vector<std::string>{runs[3].id, runs[5].id}));
  EXPECT_EQ(ids_in(dir / "results.csv"),
            (std::vector<std::string>{runs[0].id, runs[1].id, runs[2].id, runs[4].id}));
  EXPECT_EQ(fs::file_size(shard_file(dir, 2)), shard2_size);  // the shard file is not changed
  const std::string text = describe(report);
  EXPECT_NE(text.find("4 of 6 runs"), std::string::npos) << text;
  EXPECT_NE(text.find("shard 2/2 (array task 1)"), std::string::npos) << text;
  EXPECT_NE(text.find("cut row"), std::string::npos) << text;
  EXPECT_NE(text.find("2 of 3 runs missing: " + runs[3].id + ", " + runs[5].id), std::string::npos)
      << text;

  const std::string merged = read_text(dir / "results.csv");
  EXPECT_EQ(merge_shards(dir).merged, 4u);
  EXPECT_EQ(read_text(dir / "results.csv"), merged);  // idempotent

  // The shard is run again (it resumes: the cut row is dropped, the two runs appended).
  append(shard_file(dir, 2), spec, 5);
  append(shard_file(dir, 2), spec, 3);
  const MergeReport full = merge_shards(dir);
  EXPECT_TRUE(full.complete());
  EXPECT_EQ(full.failed, 2u);
  EXPECT_NE(describe(full).find("complete"), std::string::npos);
  std::vector<std::string> all;
  for (const auto& r : runs) {
    all.push_back(r.id);
  }
  EXPECT_EQ(ids_in(dir / "results.csv"), all);
  // The rows are the shards' rows, byte for byte.
  const std::string shards = read_text(shard_file(dir, 1)) + read_text(shard_file(dir, 2));
  for (const auto& [id, line] : read_results_table(dir / "results.csv").rows) {
    EXPECT_NE(shards.find(line + "\n"), std::string::npos) << id;
  }
}

TEST(SweepMerge, RowsAlreadyInResultsCsvCountSoAPlainSweepCanFillTheGaps) {
  const fs::path dir = testing::fresh_dir("SweepMerge_fill");
  const SweepSpec spec = six_runs();
  check_or_record_plan(dir, spec, 2);
  for (const std::size_t k : {0u, 2u, 4u}) {
    append(shard_file(dir, 1), spec, k);
  }
  EXPECT_EQ(merge_shards(dir).merged, 3u);  // shard 2 never started
  EXPECT_NE(describe(merge_shards(dir)).find("no results-shard-2-of-2.csv"), std::string::npos);
  // A plain (unsharded) sweep into DIR resumes from results.csv: appends the missing runs.
  check_or_record_plan(dir, spec, 0);
  for (const std::size_t k : {1u, 3u, 5u}) {
    append(dir / "results.csv", spec, k);
  }
  const MergeReport report = merge_shards(dir);
  EXPECT_TRUE(report.complete()) << describe(report);
  EXPECT_EQ(ids_in(dir / "results.csv").size(), 6u);
  EXPECT_EQ(ids_in(dir / "results.csv").at(1), spec.runs()[1].id);  // plan order again
}

TEST(SweepMerge, RefusesFilesOfAnotherSweepAndWritesNothing) {
  const fs::path dir = testing::fresh_dir("SweepMerge_refuse");
  const SweepSpec spec = six_runs();
  EXPECT_NE(thrown_message([&] { merge_shards(dir); }).find("sweep-plan.json is missing"),
            std::string::npos);
  check_or_record_plan(dir, spec, 2);
  append(shard_file(dir, 1), spec, 0);
  merge_shards(dir);
  const std::string before = read_text(dir / "results.csv");

  // A shard of a 3-way split.
  SweepResults(shard_file(dir, 1, 3), spec.grid_keys());
  std::string e = thrown_message([&] { merge_shards(dir); });
  EXPECT_NE(e.find("results-shard-1-of-3.csv: a shard of a split into 3"), std::string::npos) << e;
  fs::remove(shard_file(dir, 1, 3));
  // A row of shard 1 in shard 2's file.
  append(shard_file(dir, 2), spec, 2);
  e = thrown_message([&] { merge_shards(dir); });
  EXPECT_NE(e.find("belongs to shard 1, not 2"), std::string::npos) << e;
  fs::remove(shard_file(dir, 2));
  // A row of another sweep (seed 9 is not in the plan).
  SweepSpec other = spec;
  other.seeds = {9};
  append(shard_file(dir, 2), other, 0);
  e = thrown_message([&] { merge_shards(dir); });
  EXPECT_NE(e.find("row threeway__planner.horizon=3__seed9 is not a run of this sweep"),
            std::string::npos)
      << e;
  fs::remove(shard_file(dir, 2));
  // Another sweep's columns.
  SweepResults(shard_file(dir, 2), {"model.r_crash"});
  e = thrown_message([&] { merge_shards(dir); });
  EXPECT_NE(e.find("another sweep's results"), std::string::npos) << e;
  EXPECT_EQ(read_text(dir / "results.csv"), before);  // nothing written on refusal
}

TEST(SweepPlanFile, SameSweepNamedTwoWaysAgreesAnotherIsRefused) {
  const fs::path dir = testing::fresh_dir("SweepPlanFile");
  SweepSpec spec = six_runs();
  check_or_record_plan(dir, spec, 0);  // unsharded and no plan yet: nothing written
  EXPECT_FALSE(fs::exists(plan_path(dir)));
  check_or_record_plan(dir, spec, 3);
  const SweepPlan read = read_plan(dir);
  EXPECT_EQ(read.shards, 3);
  EXPECT_EQ(read.spec.scenarios, spec.scenarios);
  EXPECT_EQ(read.spec.runs().size(), 6u);
  SweepSpec trailing = spec;
  trailing.scenarios = {"/scenarios/./threeway/"};
  EXPECT_NO_THROW(check_or_record_plan(dir, trailing, 3));
  EXPECT_NO_THROW(check_or_record_plan(dir, spec, 0));  // a plain sweep of the same spec
  EXPECT_NE(thrown_message([&] { check_or_record_plan(dir, spec, 2); }).find("split into 3 shards"),
            std::string::npos);
  SweepSpec other = spec;
  other.seeds = {1, 2};
  EXPECT_NE(thrown_message([&] { check_or_record_plan(dir, other, 3); }).find("the seeds differ"),
            std::string::npos);
  other = spec;
  other.axes[0].values = {"3", "8"};
  EXPECT_NE(thrown_message([&] {
              check_or_record_plan(dir, other, 0);
            }).find("the values of --grid planner.horizon differ"),
            std::string::npos);
  other = spec;
  other.fixed_sets = {};
  EXPECT_NE(thrown_message([&] { check_or_record_plan(dir, other, 3); }).find("--set"),
            std::string::npos);
  EXPECT_EQ(canonical_scenario("/a/b/../c/"), "/a/c");
  EXPECT_EQ(canonical_scenario("x"), (fs::current_path() / "x").string());
}

}  // namespace
}  // namespace crossplan::sim
